#!/usr/bin/env python3
"""Writes the seed corpus of one fuzz harness into OUT_DIR, plus fuzz/regression/NAME/*.
Usage: seeds.py NAME SOURCE_DIR OUT_DIR. A new harness adds one function to SEEDS."""
import hashlib
import pathlib
import re
import sys

RAW_STRING = re.compile(r'R"([^(\s]{0,16})\((.*?)\)\1"', re.S)


def raw_strings(files, needle_any):
    """The C++ raw string literals R"(...)" in `files` that contain one of `needle_any`."""
    for path in files:
        for match in RAW_STRING.finditer(path.read_text(encoding="utf-8")):
            text = match.group(2)
            if any(needle in text for needle in needle_any):
                yield text.encode("utf-8")


def scenario_seeds(source):
    """examples/*.toml, the scenarios spelled out in tests/io/ (TOML or JSON), and one structured
    input (fuzz/contract.hpp: 0xff, base index) per base scenario of scenario_contract.cpp."""
    yield from (path.read_bytes() for path in sorted((source / "examples").glob("*.toml")))
    yield from raw_strings(sorted((source / "tests" / "io").glob("*.cpp")), ["[time]", '"time"'])
    contract = (source / "fuzz" / "scenario_contract.cpp").read_text(encoding="utf-8")
    bases = contract.count('R"({"time"')
    yield from (bytes([0xFF, index]) for index in range(bases))


def sweep_seeds(source):
    """examples/sweep_*.toml, and the specs spelled out in tests/studies/ and tests/cli/sweep_test.cpp:
    as written, and (most are fragments that the tests complete with a base) followed by the inline
    base of examples/sweep_fig11.toml (the fuzzer reads no base file)."""
    examples = sorted((source / "examples").glob("sweep_*.toml"))
    yield from (path.read_bytes() for path in examples)
    fig11 = (source / "examples" / "sweep_fig11.toml").read_text(encoding="utf-8")
    start = fig11.index("[base.time]")
    end = fig11.index("[[axis]]", start)
    base = fig11[start:end].encode("utf-8")
    tests = sorted((source / "tests" / "studies").glob("*.cpp"))
    tests.append(source / "tests" / "cli" / "sweep_test.cpp")
    for text in raw_strings(tests, ["[[axis]]", "[[zip]]", "[base", "metrics"]):
        yield text
        if b"[base" not in text and b"base =" not in text:
            yield text + b"\n" + base


SEEDS = {"scenario": scenario_seeds, "sweep": sweep_seeds}


def main():
    name, source, out = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    out.mkdir(parents=True, exist_ok=True)
    seeds = list(SEEDS[name](source))
    seeds += [path.read_bytes() for path in sorted((source / "fuzz" / "regression" / name).glob("*"))]
    for seed in seeds:
        (out / hashlib.sha1(seed).hexdigest()).write_bytes(seed)
    print(f"{name}: {len(seeds)} seeds", file=sys.stderr)


if __name__ == "__main__":
    main()
