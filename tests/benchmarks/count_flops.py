#!/usr/bin/env python3
"""Floating-point operations per trial-step, counted from the executed instructions.

    count_flops.py PROBE TRIAL_FILE [--mass-point] [--quadrature gauss 8 5] [--steps 100 300]

PROBE is deckwake_flop_probe (tests/benchmarks/flop_probe.cpp) from a build valgrind can decode
(valgrind 3.19 has no AVX-512: configure with -DDECKWAKE_SIMD=avx2). The probe flies one batch of
trials (the pack width, no padding) through the scalar reference build of the kernel at two step
counts under callgrind (--dump-instr=yes); the difference of the two runs, divided by the trials, is
a trial-step's own work, free of set-up and trim. Each executed instruction of the probe is
classified from `objdump -d`: the convention is Intel's FP_ARITH counters (add, sub, mul, div, sqrt,
min, max, horizontal adds and reciprocal estimates count one per lane; a fused multiply-add counts
two; scalar "sd" one lane, packed "pd" two, four or eight by register width). Comparisons, blends,
bit operations, conversions and moves are not counted, nor is the work inside shared libraries
(libm, libc: their instructions are reported apart as "other objects"; a step calls none but libc's
memory functions and std::remainder, which is exact). The synthesiser's step is multiversioned
(target_clones): valgrind 3.19 reports no AVX-512, so its AVX2 clone is the one counted. A second pair of runs collects only inside the kernel
(kernels::AdvanceRotorcraftBatch: the RK4 step of the 11-DOF model and its first-stage loads), which
gives the model's share. Prints FLOPs and instructions per trial-step and the top functions.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile

ARITH = re.compile(r"^v?(add|sub|mul|div|min|max|sqrt|hadd|hsub|addsub)(sd|pd|ss|ps)$")
RECIPROCAL = re.compile(r"^v(rcp|rsqrt)(14|28)?(sd|pd|ss|ps)$")
FUSED = re.compile(r"^vfn?m(add|sub|addsub|subadd)(132|213|231)(sd|pd|ss|ps)$")
X87 = re.compile(r"^fi?(add|sub|subr|mul|div|divr|sqrt)[psl]?p?$")


def lanes(suffix, operands):
    if suffix in ("sd", "ss"):
        return 1
    width = 512 if "zmm" in operands else 256 if "ymm" in operands else 128
    return width // (64 if suffix == "pd" else 32)


def classify(binary):
    """address -> (double FLOPs, single FLOPs) for every arithmetic instruction of the binary."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", binary], check=True, capture_output=True, text=True).stdout
    table = {}
    for line in out.splitlines():
        m = re.match(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$", line)
        if not m:
            continue
        address, mnemonic, operands = int(m.group(1), 16), m.group(2), m.group(3)
        a, f = ARITH.match(mnemonic) or RECIPROCAL.match(mnemonic), FUSED.match(mnemonic)
        if a or f:
            suffix = (a or f).groups()[-1]
            n = lanes(suffix, operands) * (2 if f else 1)
            table[address] = (n, 0) if suffix in ("sd", "pd") else (0, n)
        elif X87.match(mnemonic):
            table[address] = (1, 0)
    return table


def run_callgrind(probe, args, steps, toggle):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "callgrind.out")
        command = ["valgrind", "--tool=callgrind", "--dump-instr=yes", "--compress-strings=no", "--compress-pos=no",
                   "--callgrind-out-file=" + out]
        if toggle:
            command.append("--toggle-collect=" + toggle)
        command += [probe, args.trial, str(steps)] + args.probe_args
        result = subprocess.run(command, capture_output=True, text=True)
        m = re.search(r"trials (\d+) completed (\d+)", result.stdout)
        if result.returncode != 0 or not m:
            sys.exit("count_flops: the probe failed:\n" + result.stdout + result.stderr)
        return parse_callgrind(out, os.path.realpath(probe)), int(m.group(1))


def parse_callgrind(path, probe):
    """Self cost per (object, function, address): {address: Ir} of the probe and Ir elsewhere."""
    per_address = collections.Counter()
    function_of = {}
    other_ir = 0
    obj = fn = None
    skip_next = False
    ir_column = None  # from the "positions:" header: Ir follows the positions
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if skip_next:  # the inclusive cost line of a call
                skip_next = False
                continue
            if line.startswith("positions:"):
                ir_column = len(line.split()[1:])
            elif line.startswith("ob="):
                obj = os.path.realpath(line[3:].strip()) if line[3:].strip() else obj
            elif line.startswith("fn="):
                fn = line[3:]
            elif line.startswith("calls="):
                skip_next = True
            elif line and (line[0].isdigit() or line.startswith("0x")):
                parts = line.split()
                if ir_column is None or len(parts) <= ir_column:
                    continue
                address, ir = int(parts[0], 16), int(parts[ir_column])
                if obj == probe:
                    per_address[address] += ir
                    function_of[address] = fn
                else:
                    other_ir += ir
    return per_address, function_of, other_ir


def totals(counts, table):
    per_address, function_of, other_ir = counts
    double = single = ir = 0
    by_function = collections.Counter()
    for address, n in per_address.items():
        ir += n
        d, s = table.get(address, (0, 0))
        double += d * n
        single += s * n
        by_function[function_of[address]] += d * n
    return double, single, ir, other_ir, by_function


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("probe")
    p.add_argument("trial")
    p.add_argument("--mass-point", action="store_true")
    p.add_argument("--quadrature", nargs=3, metavar=("RULE", "AZIMUTH", "RADIAL"))
    p.add_argument("--steps", nargs=2, type=int, default=[100, 300])
    args = p.parse_args()
    args.probe_args = (["mass-point"] if args.mass_point else []) + (list(args.quadrature) if args.quadrature else [])
    table = classify(args.probe)
    s1, s2 = args.steps
    print(f"count_flops: {args.trial} {' '.join(args.probe_args) or '(as the file says)'}, steps {s1} and {s2}, per trial-step")
    for label, toggle in (("trial-step (wake, turbulence, pilot, model, metrics)", None),
                          ("model (kernels::AdvanceRotorcraftBatch: RK4 + loads)", "*AdvanceRotorcraftBatch*")):
        counts_a, trials = run_callgrind(args.probe, args, s1, toggle)
        counts_b, _ = run_callgrind(args.probe, args, s2, toggle)
        a, b = totals(counts_a, table), totals(counts_b, table)
        n = (s2 - s1) * trials  # trial-steps
        print(f"  {label}: {(b[0] - a[0]) / n:.0f} FP64 flops, {(b[1] - a[1]) / n:.0f} FP32 flops, "
              f"{(b[2] - a[2]) / n:.0f} instructions per step; other objects {(b[3] - a[3]) / n:.0f} instructions per step")
        if toggle is None:
            delta = b[4] - a[4]
            for fn, flops in sorted(delta.items(), key=lambda kv: -kv[1])[:8]:
                print(f"      {flops / n:9.0f}  {fn[:150]}")


if __name__ == "__main__":
    main()
