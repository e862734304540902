#!/usr/bin/env python3
"""Generates the call-trace wrappers from the GL, GLU and GLAUX headers.

The student's shared object is linked with one `--wrap=<f>` per function we list, so each of its
calls to f lands in `__wrap_f`, which counts and forwards to the real f. Everything is derived
from the headers the student compiles against, so the list cannot drift from what students can
call. A declaration we cannot parse stops the build: a silently missing wrapper would make the
trace under-report a call, which the grader would read as "the student never called it".

Outputs (in --out-dir):
  trace_table.h      indices, counts array and name table declarations (no GL types)
  trace_wrap_gl.h    declarations of the GL/GLU __wrap_ functions
  trace_wrap_gl.cpp  their definitions, the counts array and the name table
  trace_wrap_aux.h   declarations of the aux __wrap_ functions
  trace_wrap_aux.cpp their definitions
and the response file given by --rsp.
"""

import argparse
import os
import re
import sys

# Declared by Mesa's gl.h but not exported by libOSMesa/libGLU, so a wrapper could not forward
# (and a student calling them fails to load anyway). Listed, printed, and checked for staleness.
NOT_EXPORTED = {
    "glBlendEquationSeparateATI": "not exported by libOSMesa",
    "glEGLImageTargetTexture2DOES": "EGL only, not exported by libOSMesa",
    "glEGLImageTargetRenderbufferStorageOES": "EGL only, not exported by libOSMesa",
}

# Extra work some wrappers do; {0}, {1}... are the wrapper's arguments. "pre" runs before the
# forward (it must see the arguments even if GL rejects them), "post" after it (the runtime
# presents a single-buffered frame only once GL has finished drawing it), "instead" in its place
# (the code then forwards itself).
HOOKS = {
    "glBegin": ("pre", "::glgrade::trace::detail::note_begin({0});"),
    # The runtime clears a window without AUX_ALPHA as a clear, not as a drawn quad: window.cpp.
    "glClear": ("instead", "::glgrade::trace::detail::note_clear({0}); glgrade_rt_clear({0});"),
    "glFlush": ("post", "glgrade_rt_on_flush(0);"),
    "glFinish": ("post", "glgrade_rt_on_flush(1);"),
    # A window without AUX_ALPHA keeps its (always present) alpha at 1: see window.cpp.
    "glColorMask": ("post", "glgrade_rt_on_color_mask();"),
    # The shape of each GLU quadric the program draws: in lab 4 the slices decide whether
    # gluCylinder makes a cylinder, a cube or a prism (argument 0 is the quadric object).
    "gluSphere": ("pre", "::glgrade::trace::detail::note_quadric(::glgrade::trace::detail::"
                         "Quadric::sphere, {1}, 0, 0, {2}, {3}, 0, 0);"),
    "gluCylinder": ("pre", "::glgrade::trace::detail::note_quadric(::glgrade::trace::detail::"
                           "Quadric::cylinder, {1}, {2}, {3}, {4}, {5}, 0, 0);"),
    "gluDisk": ("pre", "::glgrade::trace::detail::note_quadric(::glgrade::trace::detail::"
                       "Quadric::disk, {1}, {2}, 0, {3}, {4}, 0, 360);"),
    "gluPartialDisk": ("pre", "::glgrade::trace::detail::note_quadric(::glgrade::trace::detail::"
                              "Quadric::partial_disk, {1}, {2}, 0, {3}, {4}, {5}, {6});"),
}

C_TYPE_KEYWORDS = {
    "void", "char", "short", "int", "long", "float", "double", "signed", "unsigned", "_Bool",
    "bool", "wchar_t",
}
QUALIFIERS = {"const", "volatile", "struct", "union", "enum"}

IDENT = re.compile(r"[A-Za-z_]\w*")
TOKEN = re.compile(r"[A-Za-z_]\w*|\*|\[[^\]]*\]|\S")


class ParseError(Exception):
    pass


def strip_comments_and_preprocessor(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    out = []
    continuing = False
    for line in text.split("\n"):
        directive = continuing or line.lstrip().startswith("#")
        continuing = directive and line.rstrip().endswith("\\")
        out.append("" if directive else line)
    return "\n".join(out)


def statements(text):
    """Top-level statements, with any `extern "C" {` or brace prefix removed."""
    for raw in strip_comments_and_preprocessor(text).split(";"):
        stmt = re.split(r"[{}]", raw)[-1]
        stmt = " ".join(stmt.split())
        if stmt:
            yield stmt


def parse_param(text, index, proto):
    """Returns (type_prefix, array_suffix) with any parameter name dropped."""
    if "(" in text or ")" in text or "..." in text:
        raise ParseError(f"unsupported parameter '{text}' in: {proto}")
    tokens = TOKEN.findall(text)
    suffix = ""
    while tokens and tokens[-1].startswith("["):
        suffix = tokens.pop() + suffix
    if not tokens:
        raise ParseError(f"empty parameter {index} in: {proto}")
    last = tokens[-1]
    earlier_types = [t for t in tokens[:-1] if IDENT.fullmatch(t) and t not in QUALIFIERS]
    named = IDENT.fullmatch(last) and last not in C_TYPE_KEYWORDS | QUALIFIERS and earlier_types
    if named:
        tokens = tokens[:-1]
    if not any(IDENT.fullmatch(t) and t not in QUALIFIERS for t in tokens):
        raise ParseError(f"parameter {index} has no type: '{text}' in: {proto}")
    return " ".join(tokens).replace(" *", "*"), suffix


def parse_prototype(stmt, entry_re):
    m = entry_re.fullmatch(stmt)
    if not m:
        raise ParseError(f"cannot parse prototype: {stmt}")
    ret = " ".join(TOKEN.findall(m.group("ret"))).replace(" *", "*")
    params_text = m.group("params").strip()
    params = []
    if params_text not in ("", "void"):
        for i, p in enumerate(params_text.split(",")):
            params.append(parse_param(p.strip(), i, stmt))
    return {"name": m.group("name"), "ret": ret, "params": params, "text": stmt}


GL_PROTO = re.compile(
    r"GLAPI\s+(?P<ret>.+?)\s*\b(?:GLAPIENTRY|APIENTRY)\s+(?P<name>\w+)\s*\((?P<params>.*)\)")
AUX_PROTO = re.compile(r"(?P<ret>.+?)\s*\bAPIENTRY\s+(?P<name>\w+)\s*\((?P<params>.*)\)")


def parse_gl_header(path, prefix):
    protos = []
    for stmt in statements(open(path, encoding="utf-8", errors="replace").read()):
        if stmt.startswith("typedef"):
            continue
        if re.search(r"\bGLAPI\b|\bGLAPIENTRY\b|\bAPIENTRY\b", stmt):
            p = parse_prototype(stmt, GL_PROTO)
            if not p["name"].startswith(prefix):
                raise ParseError(f"unexpected function name '{p['name']}' in {path}: {stmt}")
            protos.append(p)
    return protos


def parse_aux_header(path):
    text = open(path, encoding="utf-8").read()
    protos = []
    for stmt in statements(text):
        if stmt.startswith("typedef"):
            continue
        if re.search(r"\bAPIENTRY\b", stmt):
            protos.append(parse_prototype(stmt, AUX_PROTO))
        elif re.search(r"\baux\w*\s*\(", stmt):
            raise ParseError(f"aux function declared without APIENTRY in {path}: {stmt}")
    # `#define auxInitWindow auxInitWindowA`: students write the macro name, so we report that.
    aliases = {}
    for m in re.finditer(r"^\s*#\s*define\s+(aux\w+)\s+(aux\w+)\s*$", text, flags=re.M):
        aliases[m.group(2)] = m.group(1)
    return protos, aliases


def dedupe(protos):
    seen = {}
    for p in protos:
        old = seen.get(p["name"])
        if old and (old["ret"], old["params"]) != (p["ret"], p["params"]):
            raise ParseError(f"conflicting declarations:\n  {old['text']}\n  {p['text']}")
        seen.setdefault(p["name"], p)
    return list(seen.values())


def signature(p, name):
    args = ", ".join(f"{t} a{i}{s}" for i, (t, s) in enumerate(p["params"])) or "void"
    return f"{p['ret']} {name}({args})"


def wrapper(p, index):
    name = p["name"]
    call_args = ", ".join(f"a{i}" for i in range(len(p["params"])))
    body = [f"  ++::glgrade::trace::detail::g_counts[{index}];"]
    when, code = HOOKS.get(name, (None, None))
    if code:
        code = "  " + code.format(*[f"a{i}" for i in range(len(p["params"]))])
    if when in ("post", "instead") and p["ret"] != "void":
        raise ParseError(f"{when} hook on non-void function: {p['text']}")
    if when == "pre":
        body.append(code)
    if when == "post":
        body += [f"  {name}({call_args});", code]
    elif when == "instead":
        body.append(code)
    else:
        body.append(f"  return {name}({call_args});")
    return (f"extern \"C\" GLGRADE_WRAP_EXPORT {signature(p, '__wrap_' + name)} {{\n" +
            "\n".join(body) + "\n}\n" +
            f"static_assert(std::is_same_v<decltype(&__wrap_{name}), decltype(&{name})>);\n")


def declarations(protos):
    return "".join(f"GLGRADE_WRAP_EXPORT {signature(p, '__wrap_' + p['name'])};\n" for p in protos)


HEADER_NOTE = "/* Generated by harness/runtime/trace/gen_wrappers.py; do not edit. */\n"
EXPORT = ('#define GLGRADE_WRAP_EXPORT __attribute__((visibility("default")))\n')


def write(path, text):
    # Rewriting identical output would make ninja rebuild everything downstream on each run.
    if os.path.exists(path) and open(path, encoding="utf-8").read() == text:
        return
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gl", required=True)
    ap.add_argument("--glu", required=True)
    ap.add_argument("--aux", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--rsp", required=True)
    args = ap.parse_args()

    try:
        gl = dedupe(parse_gl_header(args.gl, "gl"))
        glu = dedupe(parse_gl_header(args.glu, "glu"))
        aux, aliases = parse_aux_header(args.aux)
        aux = dedupe(aux)
    except ParseError as e:
        sys.exit(f"gen_wrappers.py: {e}")

    names = {p["name"] for p in gl + glu + aux}
    stale = sorted(set(NOT_EXPORTED) - names)
    if stale:
        sys.exit(f"gen_wrappers.py: NOT_EXPORTED names no longer declared: {', '.join(stale)}")
    for name in sorted(NOT_EXPORTED):
        print(f"gen_wrappers.py: not wrapped: {name} ({NOT_EXPORTED[name]})")
    gl = [p for p in gl if p["name"] not in NOT_EXPORTED]
    glu = [p for p in glu if p["name"] not in NOT_EXPORTED]
    missing_hooks = sorted(set(HOOKS) - {p["name"] for p in gl + glu})
    if missing_hooks:
        sys.exit(f"gen_wrappers.py: hooked functions not found: {', '.join(missing_hooks)}")
    bad_aliases = sorted(set(aliases) - {p["name"] for p in aux})
    if bad_aliases:
        sys.exit(f"gen_wrappers.py: aux macros name undeclared functions: {bad_aliases}")

    gl_glu = gl + glu
    everything = gl_glu + aux
    n, n_gl_glu = len(everything), len(gl_glu)
    os.makedirs(args.out_dir, exist_ok=True)

    libs = ["kGl"] * len(gl) + ["kGlu"] * len(glu) + ["kAux"] * len(aux)
    table_h = (HEADER_NOTE + "#pragma once\n#include <cstddef>\n#include <cstdint>\n\n"
               "namespace glgrade::trace::detail {\n"
               f"inline constexpr std::size_t kFunctionCount = {n};\n"
               f"inline constexpr std::size_t kGlGluCount = {n_gl_glu};\n"
               "enum class Lib : unsigned char { kGl, kGlu, kAux };\n"
               "struct FunctionInfo {\n"
               "  const char* symbol;    // what the header declares, e.g. auxInitWindowA\n"
               "  const char* reported;  // what the student writes, e.g. auxInitWindow\n"
               "  Lib lib;\n};\n"
               "extern const FunctionInfo kFunctions[kFunctionCount];\n"
               "// Hidden: the wrappers reach it PC-relative, without a GOT load.\n"
               "extern std::uint64_t g_counts[kFunctionCount] "
               "__attribute__((visibility(\"hidden\")));\n"
               "void note_begin(unsigned mode) __attribute__((visibility(\"hidden\")));\n"
               "void note_clear(unsigned mask) __attribute__((visibility(\"hidden\")));\n"
               "enum class Quadric : unsigned char { sphere, cylinder, disk, partial_disk };\n"
               "void note_quadric(Quadric kind, double r1, double r2, double height, int slices,\n"
               "                  int rings, double start, double sweep)\n"
               "    __attribute__((visibility(\"hidden\")));\n"
               "}  // namespace glgrade::trace::detail\n")
    write(os.path.join(args.out_dir, "trace_table.h"), table_h)

    gl_h = (HEADER_NOTE + "#pragma once\n#include <GL/gl.h>\n#include <GL/glu.h>\n" + EXPORT +
            'extern "C" {\n' + declarations(gl_glu) + "}\n")
    write(os.path.join(args.out_dir, "trace_wrap_gl.h"), gl_h)
    aux_h = (HEADER_NOTE + "#pragma once\n#include <GL/glaux.h>\n" + EXPORT + 'extern "C" {\n' +
             declarations(aux) + "}\n")
    write(os.path.join(args.out_dir, "trace_wrap_aux.h"), aux_h)

    table_rows = "".join(
        f'    {{"{p["name"]}", "{aliases.get(p["name"], p["name"])}", Lib::{lib}}},\n'
        for p, lib in zip(everything, libs))
    gl_cpp = (HEADER_NOTE + '#include "trace_wrap_gl.h"\n#include "trace_table.h"\n'
              "#include <type_traits>\n\n"
              'extern "C" void glgrade_rt_on_flush(int is_finish);\n'
              'extern "C" void glgrade_rt_on_color_mask(void);\n'
              'extern "C" void glgrade_rt_clear(unsigned mask);\n\n'
              "namespace glgrade::trace::detail {\n"
              f"std::uint64_t g_counts[kFunctionCount];\n"
              "const FunctionInfo kFunctions[kFunctionCount] = {\n" + table_rows + "};\n"
              "}  // namespace glgrade::trace::detail\n\n" +
              "".join(wrapper(p, i) for i, p in enumerate(gl_glu)))
    write(os.path.join(args.out_dir, "trace_wrap_gl.cpp"), gl_cpp)
    aux_cpp = (HEADER_NOTE + '#include "trace_wrap_aux.h"\n#include "trace_table.h"\n'
               "#include <type_traits>\n\n" +
               "".join(wrapper(p, n_gl_glu + i) for i, p in enumerate(aux)))
    write(os.path.join(args.out_dir, "trace_wrap_aux.cpp"), aux_cpp)

    write(args.rsp, "".join(f"--wrap={p['name']}\n" for p in everything))
    print(f"gen_wrappers.py: {n} wrappers ({len(gl)} GL, {len(glu)} GLU, {len(aux)} aux)")


if __name__ == "__main__":
    main()
