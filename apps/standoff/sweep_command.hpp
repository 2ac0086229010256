#pragma once
// Shared by the serial and the MPI drivers of `standoff sweep` (sweep_command.cpp, sweep_mpi.cpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "standoff/studies/sweep.hpp"

namespace standoff::cli {

// Whether this process was started by mpirun/mpiexec/srun (their environment variables:
// OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK, ...).
bool running_under_mpi();

// The database of a sweep in `out` (created, or reopened with resume) and the cases still to run.
struct SweepSetup {
  std::unique_ptr<studies::ResultStore> store;
  std::vector<std::size_t> pending;
  std::size_t already_done = 0;
  std::size_t already_failed = 0;
};
SweepSetup open_sweep(const studies::SweepPlan& plan, const std::string& out, bool resume);

// results.csv and run.json from out/results.sqlite (written last); returns the rows exported.
std::size_t export_results(const std::filesystem::path& out, double elapsed_s, int processes,
                           int threads);
int finish_sweep(const std::string& out, double elapsed_s, int processes, int threads,
                 std::size_t ran);

int run_sweep_serial(const studies::SweepPlan& plan, const std::string& out, int threads,
                     bool resume, bool show_progress);
// Rank 0 writes the database and hands cases out on request; every rank computes.
int run_sweep_mpi(const std::string& spec_path, const std::string& out, int threads, bool resume,
                  bool show_progress);

}  // namespace standoff::cli
