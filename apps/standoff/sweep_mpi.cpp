// `mpirun -np P standoff sweep SPEC --out DIR`: the cases of one sweep over P processes.
//
// Every rank parses the spec and expands the same plan (deterministic). Rank 0 owns the database:
// it runs its own worker threads on the shared list of pending cases and, from its main thread,
// hands chunks of the same list to the other ranks on request and stores every result (MPI calls
// from the main thread only: MPI_THREAD_FUNNELED). A worker keeps two requests outstanding, so the
// next chunk is already there when it finishes one; each message carrying results is also a
// request. When no case is left rank 0 answers a request with an empty chunk; a worker stops
// after its two outstanding requests have been answered that way. A case's result does not depend
// on the rank that ran it, so the table is the serial run's (seconds aside).
#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <iostream>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "sweep_command.hpp"

namespace standoff::cli {
namespace {

using studies::CaseResult;
using studies::CaseStatus;

constexpr int kTagResults = 1;  // worker → rank 0: results (possibly none), and a request
constexpr int kTagChunk = 2;    // rank 0 → worker: case indices (none: stop)
constexpr int kOutstandingRequests = 2;

// ---- results as bytes
template <typename T>
void put(std::vector<char>& buffer, const T& value) {
  const auto* bytes = reinterpret_cast<const char*>(&value);
  buffer.insert(buffer.end(), bytes, bytes + sizeof(T));
}
template <typename T>
T take(const std::vector<char>& buffer, std::size_t& position) {
  if (position + sizeof(T) > buffer.size()) throw InternalError("sweep (MPI): truncated result message");
  T value;
  std::memcpy(&value, buffer.data() + position, sizeof(T));
  position += sizeof(T);
  return value;
}

std::vector<char> encode(const std::vector<CaseResult>& results) {
  std::vector<char> buffer;
  put<std::uint32_t>(buffer, static_cast<std::uint32_t>(results.size()));
  for (const CaseResult& result : results) {
    put<std::uint64_t>(buffer, result.index);
    put<std::uint8_t>(buffer, static_cast<std::uint8_t>(result.status));
    put<double>(buffer, result.seconds);
    put<std::uint32_t>(buffer, static_cast<std::uint32_t>(result.metrics.size()));
    for (const double metric : result.metrics) put<double>(buffer, metric);
    put<std::uint32_t>(buffer, static_cast<std::uint32_t>(result.error.size()));
    buffer.insert(buffer.end(), result.error.begin(), result.error.end());
  }
  return buffer;
}

std::vector<CaseResult> decode(const std::vector<char>& buffer) {
  std::size_t position = 0;
  const auto count = take<std::uint32_t>(buffer, position);
  std::vector<CaseResult> results(count);
  for (CaseResult& result : results) {
    result.index = take<std::uint64_t>(buffer, position);
    result.status = static_cast<CaseStatus>(take<std::uint8_t>(buffer, position));
    result.seconds = take<double>(buffer, position);
    result.metrics.resize(take<std::uint32_t>(buffer, position));
    for (double& metric : result.metrics) metric = take<double>(buffer, position);
    const auto length = take<std::uint32_t>(buffer, position);
    if (position + length > buffer.size()) throw InternalError("sweep (MPI): truncated result message");
    result.error.assign(buffer.data() + position, length);
    position += length;
  }
  return results;
}

// ---- worker ranks
void work(const studies::SweepPlan& plan, int threads) {
  const std::vector<char> empty = encode({});
  for (int r = 0; r < kOutstandingRequests; ++r) {
    MPI_Send(empty.data(), static_cast<int>(empty.size()), MPI_BYTE, 0, kTagResults,
             MPI_COMM_WORLD);
  }
  int outstanding = kOutstandingRequests;
  while (outstanding > 0) {
    MPI_Status status;
    MPI_Probe(0, kTagChunk, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_UINT64_T, &count);
    std::vector<std::uint64_t> chunk(static_cast<std::size_t>(count));
    MPI_Recv(chunk.data(), count, MPI_UINT64_T, 0, kTagChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (chunk.empty()) {
      --outstanding;
      continue;
    }
    const std::vector<std::size_t> indices(chunk.begin(), chunk.end());
    std::vector<CaseResult> results;
    studies::SweepOptions options;
    options.threads = threads;
    options.on_results = [&](std::vector<CaseResult>&& batch) {
      for (CaseResult& result : batch) results.push_back(std::move(result));
    };
    studies::execute_sweep(plan, indices, options);
    const std::vector<char> message = encode(results);
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagResults,
             MPI_COMM_WORLD);
  }
}

// ---- rank 0
int coordinate(const studies::SweepPlan& plan, const std::string& out, int threads,
               bool show_progress, int ranks, SweepSetup& setup) {
  const std::vector<std::size_t>& pending = setup.pending;
  std::atomic<std::size_t> cursor{0};
  std::mutex mutex;
  std::deque<std::vector<CaseResult>> local_batches;
  std::atomic<bool> local_finished{false};
  std::exception_ptr local_failure;
  const auto start = std::chrono::steady_clock::now();

  std::thread local([&]() {
    try {
      studies::SweepOptions options;
      options.threads = threads;
      options.shared_cursor = &cursor;
      options.on_results = [&](std::vector<CaseResult>&& batch) {
        std::lock_guard lock(mutex);
        local_batches.push_back(std::move(batch));
      };
      studies::execute_sweep(plan, pending, options);
    } catch (...) {
      local_failure = std::current_exception();
    }
    local_finished = true;
  });

  std::vector<int> stops_sent(static_cast<std::size_t>(ranks), 0);
  int workers_done = 0;
  std::size_t done = 0;
  std::size_t failed = setup.already_failed;
  auto last_progress = start;
  const auto store_batch = [&](const std::vector<CaseResult>& batch) {
    if (batch.empty()) return;
    setup.store->write(batch);
    done += batch.size();
    for (const CaseResult& result : batch) failed += result.status != CaseStatus::ok;
  };
  const auto total_threads = static_cast<std::size_t>(ranks) * static_cast<std::size_t>(threads);
  try {
    while (workers_done < ranks - 1 || !local_finished) {
      bool idle = true;
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResults, MPI_COMM_WORLD, &flag, &status);
      if (flag != 0) {
        idle = false;
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        std::vector<char> message(static_cast<std::size_t>(bytes));
        MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagResults, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        store_batch(decode(message));
        // The reply: the next chunk (smaller towards the end, so that ranks finish together).
        const std::size_t taken = cursor.load();
        const std::size_t remaining = taken < pending.size() ? pending.size() - taken : 0;
        const std::size_t size = std::clamp<std::size_t>(remaining / (4 * total_threads), 1, 64);
        const std::size_t first = cursor.fetch_add(size);
        std::vector<std::uint64_t> chunk;
        for (std::size_t i = first; i < std::min(first + size, pending.size()); ++i) {
          chunk.push_back(pending[i]);
        }
        MPI_Send(chunk.data(), static_cast<int>(chunk.size()), MPI_UINT64_T, status.MPI_SOURCE,
                 kTagChunk, MPI_COMM_WORLD);
        if (chunk.empty() &&
            ++stops_sent[static_cast<std::size_t>(status.MPI_SOURCE)] == kOutstandingRequests) {
          ++workers_done;
        }
      }
      std::deque<std::vector<CaseResult>> batches;
      {
        std::lock_guard lock(mutex);
        batches.swap(local_batches);
      }
      for (const auto& batch : batches) {
        idle = false;
        store_batch(batch);
      }
      const auto now = std::chrono::steady_clock::now();
      if (show_progress && now - last_progress >= std::chrono::seconds(1)) {
        last_progress = now;
        studies::SweepProgress progress;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        progress.done = setup.already_done + done;
        progress.total = plan.cases.size();
        progress.failed = failed;
        progress.cases_per_s = elapsed > 0 ? done / elapsed : 0.0;
        progress.eta_s = progress.cases_per_s > 0 && pending.size() > done
                             ? (pending.size() - done) / progress.cases_per_s
                             : 0.0;
        print_progress(studies::format_progress(progress) + fmt::format(" ({} processes)", ranks));
      }
      if (idle) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  } catch (...) {
    local.join();
    throw;
  }
  local.join();
  if (local_failure) std::rethrow_exception(local_failure);
  for (const auto& batch : local_batches) store_batch(batch);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  setup.store.reset();
  return finish_sweep(out, elapsed, ranks, threads, pending.size());
}

}  // namespace

int run_sweep_mpi(const std::string& spec_path, const std::string& out, int threads, bool resume,
                  bool show_progress) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  int ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Every rank reads the spec; a bad one fails identically everywhere, and rank 0 reports it.
  std::optional<studies::SweepPlan> plan;
  std::string error;
  try {
    plan = studies::plan_sweep(studies::load_sweep_spec(spec_path));
  } catch (const Error& failure) {
    error = failure.what();
  }
  // Rank 0 opens the database; the others learn whether that worked.
  SweepSetup setup;
  int ready = error.empty() ? 1 : 0;
  if (rank == 0 && ready == 1) {
    try {
      setup = open_sweep(*plan, out, resume);
    } catch (const Error& failure) {
      error = failure.what();
      ready = 0;
    }
  }
  MPI_Bcast(&ready, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (ready == 0) {
    MPI_Finalize();
    if (rank == 0) throw InputError(error);
    return 2;
  }
  if (rank == 0) {
    print_progress(fmt::format("sweep: {} MPI processes x {} threads", ranks, threads));
  }
  int status = 0;
  try {
    if (rank == 0) {
      status = coordinate(*plan, out, threads, show_progress, ranks, setup);
    } else {
      work(*plan, threads);
    }
  } catch (const std::exception& failure) {
    print_error(fmt::format("sweep (MPI rank {}): {}", rank, failure.what()));
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return status;
}

}  // namespace standoff::cli
