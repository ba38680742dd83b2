#!/usr/bin/env python3
"""Drift check: include/srp/srp.h against the Python and Rust bindings (standard library only).

Parses the header's SRP_API functions, typedef structs, callback typedefs and integer SRP_*
macros, then compares them with
  - bindings/python/srp/_ffi.py (imported on its own: ctypes only, no numpy, no libsrp.so): the
    FUNCTIONS table (name, result and argument types), the ctypes Structures' _fields_ (names,
    order, types), the CFUNCTYPE callbacks and the constants;
  - bindings/rust/srp-sys/src/lib.rs (parsed as text): the extern "C" block, the #[repr(C)]
    structs, the callback type aliases and the constants;
checks that every header function is used by the safe layers (bindings/python/srp/*.py other
than _ffi.py, bindings/rust/srp/src/*.rs) and that the packages' versions are the header's.
Types are compared in a canonical form ("*const srp_frame", "f64[3]", "fn(*mut void)->i32"); Python
cannot express const, and its c_size_t is c_uint64.
Usage: check_bindings.py [REPO_ROOT]. Exit status 1 lists every disagreement.
"""
import ctypes
import importlib.util
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
HEADER = ROOT / "include/srp/srp.h"  # with the sub-headers it includes (public_header_text)
PY_FFI = ROOT / "bindings/python/srp/_ffi.py"
PY_PKG = ROOT / "bindings/python/srp"
RS_SYS = ROOT / "bindings/rust/srp-sys/src/lib.rs"
RS_SAFE = ROOT / "bindings/rust/srp/src"

C_SCALARS = {"int32_t": "i32", "uint32_t": "u32", "int64_t": "i64", "uint64_t": "u64", "size_t": "usize",
             "double": "f64", "float": "f32", "uint8_t": "u8", "int8_t": "i8", "char": "char", "void": "void",
             "int": "i32"}
RS_SCALARS = {"i32": "i32", "u32": "u32", "i64": "i64", "u64": "u64", "usize": "usize", "f64": "f64",
              "f32": "f32", "u8": "u8", "i8": "i8", "c_char": "char", "c_void": "void", "c_int": "i32"}


def public_header_text():
    """srp.h followed by each sub-header it includes as "srp/NAME.h", in that order."""
    text = HEADER.read_text()
    parts = [text]
    for name in re.findall(r'^#include "srp/([a-z_]+\.h)"', text, re.M):
        parts.append((HEADER.parent / name).read_text())
    return "\n".join(parts)


def signature(ret, args):
    """Canonical form of a function pointer type, named (typedef) or inline."""
    return "fn(%s)->%s" % (", ".join(args), ret)


# ---- the header ---------------------------------------------------------------------------------
class Header:
    def __init__(self, text):
        text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
        text = re.sub(r"//[^\n]*", " ", text)
        self.scalars = {n: t for t, n in re.findall(r"typedef\s+(\w+)\s+(srp_\w+)\s*;", text)}
        self.opaque = set(re.findall(r"typedef\s+struct\s+(\w+)\s+\1\s*;", text))
        self.fntypes = {}
        for ret, name, args in re.findall(r"typedef\s+([\w\s\*]+?)\s*\(\s*\*\s*(\w+)\s*\)\s*\(([^)]*)\)\s*;", text):
            self.fntypes[name] = (self.ctype(ret), [t for _, t in self.params(args)])
        self.structs = {}
        for name, body, tail in re.findall(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
            fields = []
            for decl in body.split(";"):
                decl = " ".join(decl.split())
                if not decl:
                    continue
                fp = re.match(r"(.+?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", decl)
                if fp:  # an inline function pointer: ret (*name)(args)
                    fields.append((fp.group(2), signature(self.ctype(fp.group(1)),
                                                          [t for _, t in self.params(fp.group(3))])))
                    continue
                m = re.match(r"((?:const\s+)?\w+)\s+(.*)$", decl)
                for d in m.group(2).split(","):
                    dm = re.match(r"\s*(\*?\s*(?:const\s*)?\**)\s*(\w+)\s*(?:\[\s*(\w+)\s*\])?\s*$", d)
                    t = self.ctype(m.group(1) + " " + dm.group(1))
                    if dm.group(3):
                        t += "[%s]" % dm.group(3)
                    fields.append((dm.group(2), t))
            self.structs[name] = fields
        self.functions = {}
        for ret, name, args in re.findall(r"SRP_API\s+([\w\s\*]+?)\s*\b(srp_\w+)\s*\(([^)]*)\)\s*;", text):
            self.functions[name] = (self.ctype(ret), [t for _, t in self.params(args)])
        self.order = list(self.functions)
        self.constants = {}
        for name, value in re.findall(r"#define\s+(SRP_\w+)[ \t]+([^\n]+)", text):
            try:
                self.constants[name] = int(eval(value, {"__builtins__": {}}, dict(self.constants)))
            except Exception:
                pass  # SRP_API and other non-integer macros

    def params(self, args):
        args = " ".join(args.split())
        if args in ("", "void"):
            return []
        out = []
        for a in args.split(","):
            m = re.match(r"(.*?)(\w+)\s*$", a.strip())
            out.append((m.group(2), self.ctype(m.group(1))))
        return out

    def ctype(self, decl):
        """Canonical form of a C type: base after resolving typedefs, one '*const '/'*mut ' per level."""
        toks = decl.replace("*", " * ").split()
        stars = toks.count("*")
        base_const = toks and toks[0] == "const"
        base = [t for t in toks if t not in ("*", "const")][0]
        if base in self.fntypes:
            b = signature(*self.fntypes[base])
        elif base in self.scalars:
            b = C_SCALARS[self.scalars[base]]
        else:
            b = C_SCALARS.get(base, base)
        for level in range(stars):
            b = ("*const " if level == 0 and base_const else "*mut ") + b
        return b


# ---- Python ---------------------------------------------------------------------------------------
def py_model():
    spec = importlib.util.spec_from_file_location("srp_ffi_checked", PY_FFI)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    fnames = {id(v): k for k, v in vars(mod).items()
              if isinstance(v, type) and issubclass(v, ctypes._CFuncPtr) and k.startswith("srp_")}
    simple = {ctypes.c_int32: "i32", ctypes.c_uint32: "u32", ctypes.c_int64: "i64", ctypes.c_uint64: "u64",
              ctypes.c_double: "f64", ctypes.c_float: "f32", ctypes.c_uint8: "u8", ctypes.c_int8: "i8",
              ctypes.c_char: "char", None: "void", ctypes.c_void_p: "*void", ctypes.c_char_p: "*char"}

    def canon(t):
        if t in simple:
            return simple[t]
        if isinstance(t, type) and issubclass(t, ctypes._CFuncPtr):
            return signature(canon(t._restype_), [canon(a) for a in t._argtypes_])
        if isinstance(t, type) and issubclass(t, ctypes._Pointer):
            return "*" + canon(t._type_)
        if isinstance(t, type) and issubclass(t, ctypes.Array):
            return "%s[%d]" % (canon(t._type_), t._length_)
        if isinstance(t, type) and issubclass(t, ctypes.Structure):
            return t.__name__
        return "?%r" % (t,)

    functions = {n: (canon(r), [canon(a) for a in args]) for n, r, args in mod.FUNCTIONS}
    order = [n for n, _, _ in mod.FUNCTIONS]
    structs = {k: [(n, canon(t)) for n, t in v._fields_] for k, v in vars(mod).items()
               if isinstance(v, type) and issubclass(v, ctypes.Structure) and hasattr(v, "_fields_")
               and k.startswith("srp_")}
    opaque = {k for k, v in vars(mod).items() if isinstance(v, type) and issubclass(v, ctypes.Structure)
              and not hasattr(v, "_fields_") and k.startswith("srp_")}
    fntypes = {fnames[id(v)]: (canon(v._restype_), [canon(a) for a in v._argtypes_])
               for v in vars(mod).values() if id(v) in fnames}
    constants = {k: v for k, v in vars(mod).items() if k.startswith("SRP_") and isinstance(v, int)}
    return dict(functions=functions, order=order, structs=structs, opaque=opaque, fntypes=fntypes,
                constants=constants)


def py_form(t):
    """A header type as Python can express it: no const, size_t = uint64, char/void pointers flat."""
    t = t.replace("*const ", "*").replace("*mut ", "*").replace("usize", "u64")
    return t


# ---- Rust -----------------------------------------------------------------------------------------
def split_top(s, sep=","):
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch in "<([{":
            depth += 1
        elif ch in ">)]}" and not (ch == ">" and cur.endswith("-")):
            depth -= 1
        if ch == sep and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur)
    return [c.strip() for c in out if c.strip()]


def rs_model():
    text = RS_SYS.read_text()
    text = re.sub(r"//[^\n]*", "", text)
    aliases = {}
    fntypes = {}
    for name, rhs in re.findall(r"pub\s+type\s+(\w+)\s*=\s*(.*?);", text, flags=re.S):
        rhs = " ".join(rhs.split())
        m = re.match(r'Option<\s*unsafe\s+extern\s+"C"\s+fn\s*\((.*)\)\s*(?:->\s*(.*?))?\s*>$', rhs)
        if m:
            fntypes[name] = (m.group(1), m.group(2))
        else:
            aliases[name] = rhs

    def canon(t):
        t = " ".join(t.split()).rstrip(",")
        m = re.match(r'Option<\s*unsafe\s+extern\s+"C"\s+fn\s*\((.*)\)\s*(?:->\s*(.*?))?\s*>$', t)
        if m:
            return signature(canon(m.group(2)) if m.group(2) else "void", args_of(m.group(1)))
        m = re.match(r"\*(const|mut)\s+(.*)$", t)
        if m:
            return "*%s %s" % (m.group(1), canon(m.group(2)))
        m = re.match(r"\[(.*);\s*(\w+)\]$", t)
        if m:
            return "%s[%s]" % (canon(m.group(1)), m.group(2))
        if t in fntypes:
            a, r = fntypes[t]
            return signature(canon(r) if r else "void", args_of(a))
        if t in aliases:
            return canon(aliases[t])
        return RS_SCALARS.get(t, t)

    def args_of(s):
        return [canon(a.split(":", 1)[1]) for a in split_top(s)]

    fn_sigs = {n: (canon(r) if r else "void", args_of(a)) for n, (a, r) in fntypes.items()}
    ext = re.search(r'extern\s+"C"\s*\{(.*?)\n\}', text, flags=re.S).group(1)
    functions, order = {}, []
    for name, args, ret in re.findall(r"pub\s+fn\s+(\w+)\s*\((.*?)\)\s*(?:->\s*([^;]+))?;", ext, flags=re.S):
        functions[name] = (canon(ret) if ret else "void", args_of(args))
        order.append(name)
    structs = {}
    for name, body in re.findall(r"pub\s+struct\s+(\w+)\s*\{(.*?)\}", text, flags=re.S):
        if name.startswith("srp_"):
            fields = []
            for f in split_top(body):
                fm = re.match(r"pub\s+(?:r#)?(\w+)\s*:\s*(.*)$", f, flags=re.S)
                if fm:
                    fields.append((fm.group(1), canon(fm.group(2))))
            structs[name] = fields
    opaque = set()
    for group in re.findall(r"opaque!\((.*?)\);", text, flags=re.S):
        opaque |= {n.strip() for n in group.split(",") if n.strip()}
    constants = {}
    for name, value in re.findall(r"pub\s+const\s+(SRP_\w+)\s*:\s*\w+\s*=\s*(.*?);", text, flags=re.S):
        constants[name] = int(eval(" ".join(value.split()), {"__builtins__": {}}, dict(constants)))
    return dict(functions=functions, order=order, structs=structs, opaque=opaque, fntypes=fn_sigs,
                constants=constants)


# ---- comparison -----------------------------------------------------------------------------------
def compare(lang, h, b, form):
    errs = []
    for name in h.order:
        if name not in b["functions"]:
            errs.append("%s: function %s is missing" % (lang, name))
            continue
        hr, ha = h.functions[name]
        br, ba = b["functions"][name]
        if len(ha) != len(ba):
            errs.append("%s: %s takes %d arguments in the header, %d in the binding" % (lang, name, len(ha), len(ba)))
        for i, (x, y) in enumerate(zip(ha, ba)):
            if form(x) != y:
                errs.append("%s: %s argument %d is %s in the header, %s in the binding" % (lang, name, i + 1, x, y))
        if form(hr) != br:
            errs.append("%s: %s returns %s in the header, %s in the binding" % (lang, name, hr, br))
    for name in b["functions"]:
        if name not in h.functions:
            errs.append("%s: function %s is not in the header" % (lang, name))
    for name in sorted({n for n in b["order"] if b["order"].count(n) > 1}):
        errs.append("%s: function %s is declared more than once" % (lang, name))
    common = [n for n in b["order"] if n in h.functions]
    if common != [n for n in h.order if n in b["functions"]]:
        errs.append("%s: functions are not in header order (keep them so: additions are then obvious)" % lang)
    for name, fields in h.structs.items():
        got = b["structs"].get(name)
        if got is None:
            errs.append("%s: struct %s is missing" % (lang, name))
            continue
        want = [(n, form(t)) for n, t in fields]
        if [n for n, _ in want] != [n for n, _ in got]:
            errs.append("%s: struct %s fields are %s in the header, %s in the binding"
                        % (lang, name, [n for n, _ in want], [n for n, _ in got]))
        else:
            for (n, t), (_, u) in zip(want, got):
                if t != u:
                    errs.append("%s: %s.%s is %s in the header, %s in the binding" % (lang, name, n, t, u))
    for name in b["structs"]:
        if name not in h.structs:
            errs.append("%s: struct %s is not in the header" % (lang, name))
    for name in h.opaque ^ b["opaque"]:
        errs.append("%s: opaque handle %s is in only one of header and binding" % (lang, name))
    for name, (ret, args) in h.fntypes.items():
        got = b["fntypes"].get(name)
        want = (form(ret), [form(a) for a in args])
        if got is None:
            errs.append("%s: callback type %s is missing" % (lang, name))
        elif got != want:
            errs.append("%s: callback type %s is %s in the header, %s in the binding" % (lang, name, want, got))
    for name, value in h.constants.items():
        if name not in b["constants"]:
            errs.append("%s: constant %s is missing" % (lang, name))
        elif b["constants"][name] != value:
            errs.append("%s: %s = %d in the header, %d in the binding" % (lang, name, value, b["constants"][name]))
    for name in b["constants"]:
        if name not in h.constants:
            errs.append("%s: constant %s is not in the header" % (lang, name))
    return errs


def coverage(lang, h, files):
    text = "\n".join(p.read_text() for p in files)
    return ["%s: no wrapper uses %s (add one to the safe layer)" % (lang, n)
            for n in h.order if not re.search(r"\b%s\b" % n, text)]


def versions(h):
    """pyproject.toml's and the two crates' package versions against SRP_VERSION_*."""
    want = "%d.%d.%d" % (h.constants["SRP_VERSION_MAJOR"], h.constants["SRP_VERSION_MINOR"],
                         h.constants["SRP_VERSION_PATCH"])
    errs = []
    for path, pattern in ((ROOT / "bindings/python/pyproject.toml", r'(?m)^version = "([^"]+)"'),
                          (ROOT / "bindings/rust/srp-sys/Cargo.toml", r'(?m)^version = "([^"]+)"'),
                          (ROOT / "bindings/rust/srp/Cargo.toml", r'(?m)^version = "([^"]+)"')):
        m = re.search(pattern, path.read_text())
        if not m or m.group(1) != want:
            errs.append("%s: package version %s, the header says %s"
                        % (path.relative_to(ROOT), m.group(1) if m else "missing", want))
    return errs


def main():
    h = Header(public_header_text())
    if not h.functions or not h.structs:
        print("check_bindings: parsed nothing from %s" % HEADER)
        return 1
    errs = compare("python", h, py_model(), py_form)
    errs += compare("rust", h, rs_model(), lambda t: t)
    errs += coverage("python", h, [p for p in PY_PKG.glob("*.py") if p.name != "_ffi.py"])
    errs += coverage("rust", h, sorted(RS_SAFE.glob("*.rs")))
    errs += versions(h)
    for e in errs:
        print(e)
    print("check_bindings: %d functions, %d structs, %d callback types, %d constants in %s; %d problems"
          % (len(h.functions), len(h.structs), len(h.fntypes), len(h.constants), HEADER.relative_to(ROOT), len(errs)))
    return 1 if errs else 0


if __name__ == "__main__":
    sys.exit(main())
