#!/usr/bin/env python3
"""The build has no fused multiply-add anywhere in `clod`.

The hot loops have AVX2 and AVX-512 versions beside the baseline one (core/multiversion.hpp), picked
at load time for the CPU at hand. They give the same bits only if none of them fuses a * b + c
into one rounding: the build asks for no contraction (-ffp-contract=off), and GCC 12 still
vectorised a quaternion product into vfmaddsub in an x86-64-v4 version once. This test
disassembles the executable and fails on any FMA instruction, and checks that the versions are
there at all (so that it cannot pass on a binary without them).
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
objdump = shutil.which("objdump")
t.check(objdump is not None, "objdump (binutils) is installed")
if objdump:
    text = subprocess.run([objdump, "-d", "--no-show-raw-insn", t.clod], check=True,
                          capture_output=True, text=True).stdout
    fma = re.compile(r"\bvfn?m(add|sub)\w*")  # vfmadd.., vfmsub.., vfnm.., vfmaddsub..
    function = None
    hits = []
    for line in text.splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            function = m.group(1)
        elif fma.search(line):
            hits.append((function, line.strip()))
    print(f"{len(text.splitlines())} lines of disassembly, {len(hits)} FMA instructions")
    for f, line in hits[:10]:
        print(f"  {f}: {line}")
    clones = {re.sub(r"\.(avx2|arch_x86_64_v4)$", "", f)
              for f in re.findall(r"^[0-9a-f]+ <(.+\.(?:avx2|arch_x86_64_v4))>:$", text, re.M)}
    print(f"{len(clones)} functions with AVX2 or AVX-512 versions")
    t.check(len(clones) >= 3, "the multiversioned kernels are in the binary (at least 3)")
    t.check(not hits, "no fused multiply-add instruction in any version")
t.finish()
