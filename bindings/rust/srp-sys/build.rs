//! Links libsrp and generates the layout tests.
//!
//! Linking: SRP_LIB_DIR (the folder holding libsrp.so) when set, else `pkg-config srp`'s libdir,
//! else the linker's default paths. The folder is passed on to dependents as DEP_SRP_LIB_DIR and as
//! an rpath for this package's tests.
//!
//! Data: libsrp's data folder is passed on as DEP_SRP_DATA_DIR (for srp's tests and examples).
//!
//! Layout tests: the struct names and fields of srp/srp.h and the sub-headers it includes are read
//! from SRP_INCLUDE_DIR when set, else the repository's include/ when this crate sits in it, else
//! `pkg-config srp`'s includedir; a C program printing their sizeof/alignof/offsetof is compiled
//! with the system C compiler ($CC or cc) and run, and its output becomes OUT_DIR/layout_tests.rs.
use std::env;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=SRP_LIB_DIR");
    println!("cargo:rerun-if-env-changed=SRP_INCLUDE_DIR");
    println!("cargo:rerun-if-env-changed=SRP_DATA_DIR");
    println!("cargo:rerun-if-env-changed=CC");
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
    link();
    data_dir();
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    let tests = match layout_tests(&out) {
        Ok(t) => t,
        Err(e) => {
            println!("cargo:warning=srp-sys layout tests not generated: {e}");
            format!("#[test] fn layout_unchecked() {{ panic!({:?}); }}\n", e)
        }
    };
    fs::write(out.join("layout_tests.rs"), tests).unwrap();
}

/// `pkg-config --variable=NAME srp`, when pkg-config knows srp.
fn pkg_config_variable(name: &str) -> Option<String> {
    let o = Command::new("pkg-config").arg(format!("--variable={name}")).arg("srp").output().ok()?;
    let s = String::from_utf8(o.stdout).ok()?.trim().to_string();
    (o.status.success() && !s.is_empty()).then(|| s)
}

/// The variable `var` when set, else the repository's folder `repo` when this crate sits in it and
/// it holds `probe`, else `installed` of pkg-config's `variable` (None when it has none either).
fn locate(var: &str, repo: &str, probe: &str, variable: &str, installed: &str) -> Option<PathBuf> {
    if let Some(d) = env::var_os(var).filter(|d| !d.is_empty()) {
        return Some(PathBuf::from(d));
    }
    let in_repo = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap()).join("../../..").join(repo);
    if in_repo.join(probe).is_file() {
        return Some(in_repo);
    }
    pkg_config_variable(variable).map(|d| PathBuf::from(d).join(installed))
}

/// SRP_INCLUDE_DIR, else the repository's include/, else pkg-config's includedir.
fn include_dir() -> PathBuf {
    locate("SRP_INCLUDE_DIR", "include", "srp/srp.h", "includedir", "").unwrap_or_else(|| PathBuf::from("include"))
}

/// libsrp's data files (demo and tray scenes, robots) for the srp crate's tests and examples, passed
/// on as DEP_SRP_DATA_DIR: SRP_DATA_DIR, else the repository's data/, else pkg-config's
/// pkgdatadir/data (the installed share/srp/data).
fn data_dir() {
    match locate("SRP_DATA_DIR", "data", "demo_scene.json", "pkgdatadir", "data") {
        Some(d) => println!("cargo:data_dir={}", d.display()),
        None => println!("cargo:warning=libsrp's data not found (set SRP_DATA_DIR, or install libsrp for pkg-config)"),
    }
}

fn link() {
    let dir = env::var("SRP_LIB_DIR").ok().filter(|d| !d.is_empty()).or_else(|| pkg_config_variable("libdir"));
    if let Some(dir) = dir {
        println!("cargo:rustc-link-search=native={dir}");
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
        println!("cargo:lib_dir={dir}");
    }
    println!("cargo:rustc-link-lib=dylib=srp");
}

/// (struct name, field names) of every `typedef struct NAME { ... } NAME;` in the header.
fn header_structs(text: &str) -> Vec<(String, Vec<String>)> {
    let mut clean = String::new();
    let mut rest = text;
    while let Some(i) = rest.find("/*") {
        clean.push_str(&rest[..i]);
        rest = rest[i..].find("*/").map_or("", |j| &rest[i + j + 2..]);
    }
    clean.push_str(rest);
    let clean: String = clean.lines().map(|l| l.split("//").next().unwrap()).collect::<Vec<_>>().join("\n");
    let mut out = Vec::new();
    let mut rest = clean.as_str();
    while let Some(i) = rest.find("typedef struct") {
        rest = &rest[i + "typedef struct".len()..];
        let (open, semi) = match (rest.find('{'), rest.find(';')) {
            (Some(open), Some(semi)) => (open, semi),
            _ => continue,
        };
        if semi < open {
            continue; // an opaque handle: typedef struct X X;
        }
        let name = rest[..open].trim().to_string();
        let close = rest.find('}').unwrap();
        let mut fields = Vec::new();
        for decl in rest[open + 1..close].split(';') {
            let decl = decl.trim().replace("const ", "");
            if let (Some(a), Some(b)) = (decl.find("(*"), decl.find(')')) {
                // An inline function pointer: ret (*name)(args).
                fields.push(decl[a + 2..b].trim().to_string());
                continue;
            }
            let sp = match decl.find(char::is_whitespace) {
                Some(sp) => sp,
                None => continue,
            };
            for d in decl[sp..].split(',') {
                let d = d.trim().trim_start_matches('*').trim();
                let ident: String = d.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                if !ident.is_empty() {
                    fields.push(ident);
                }
            }
        }
        out.push((name, fields));
        rest = &rest[close..];
    }
    out
}

/// C field names that are Rust keywords: srp-sys spells them as raw identifiers (r#type).
const RUST_KEYWORDS: &[&str] = &[
    "as", "break", "const", "continue", "crate", "else", "enum", "extern", "false", "fn", "for", "if", "impl", "in",
    "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self", "static", "struct", "super", "trait",
    "true", "type", "unsafe", "use", "where", "while", "async", "await", "dyn", "abstract", "become", "box", "do",
    "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// srp.h followed by each sub-header it includes as "srp/NAME.h", in that order.
fn public_header_text(header: &Path) -> Result<String, String> {
    let read = |p: &Path| {
        println!("cargo:rerun-if-changed={}", p.display());
        fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))
    };
    let mut text = read(header)?;
    let subs: Vec<String> = text
        .lines()
        .filter_map(|l| l.strip_prefix("#include \"srp/"))
        .filter_map(|rest| rest.split('"').next().map(str::to_string))
        .collect();
    for name in subs {
        text.push('\n');
        text.push_str(&read(&header.with_file_name(&name))?);
    }
    Ok(text)
}

/// offsetof for the generated tests (core::mem::offset_of! needs Rust 1.77; this needs 1.51).
const OFFSET_OF: &str = "macro_rules! offset_of {
    ($t:ty, $f:tt) => {{
        let value = core::mem::MaybeUninit::<$t>::uninit();
        let base = value.as_ptr();
        // addr_of! of a field of an uninitialised value reads nothing.
        let field = unsafe { core::ptr::addr_of!((*base).$f) };
        field as usize - base as usize
    }};
}
";

fn layout_tests(out: &Path) -> Result<String, String> {
    let include = include_dir();
    let header = include.join("srp/srp.h");
    let text = public_header_text(&header)?;
    let structs = header_structs(&text);
    if structs.is_empty() {
        return Err(format!("no structs found in {}", header.display()));
    }
    let mut c = String::from("#include <stddef.h>\n#include <stdio.h>\n#include <srp/srp.h>\nint main(void) {\n");
    for (name, fields) in &structs {
        writeln!(c, "  printf(\"{name} %zu %zu\\n\", sizeof({name}), _Alignof({name}));").unwrap();
        for f in fields {
            writeln!(c, "  printf(\"{name}.{f} %zu\\n\", offsetof({name}, {f}));").unwrap();
        }
    }
    c.push_str("  return 0;\n}\n");
    let src = out.join("srp_layout.c");
    let exe = out.join("srp_layout");
    fs::write(&src, c).unwrap();
    let cc = env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = Command::new(&cc)
        .arg("-std=c11")
        .arg("-I")
        .arg(&include)
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .status()
        .map_err(|e| format!("running {cc}: {e}"))?;
    if !status.success() {
        return Err(format!("{cc} failed on {}", src.display()));
    }
    let o = Command::new(&exe).output().map_err(|e| format!("{}: {e}", exe.display()))?;
    let printed = String::from_utf8_lossy(&o.stdout).to_string();
    let mut rs = String::from("// Generated by srp-sys/build.rs from the C compiler's view of srp.h.\n");
    rs.push_str(OFFSET_OF);
    let mut current = String::new();
    for line in printed.lines() {
        let parts: Vec<&str> = line.split_whitespace().collect();
        if let [name, size, align] = parts[..] {
            if !current.is_empty() {
                rs.push_str("}\n");
            }
            current = name.to_string();
            writeln!(rs, "#[test]\n#[allow(non_snake_case)]\nfn layout_{name}() {{").unwrap();
            writeln!(rs, "    assert_eq!(core::mem::size_of::<crate::{name}>(), {size}, \"sizeof({name})\");").unwrap();
            writeln!(rs, "    assert_eq!(core::mem::align_of::<crate::{name}>(), {align}, \"alignof({name})\");")
                .unwrap();
        } else if let [path, offset] = parts[..] {
            let (name, field) = path.split_once('.').unwrap();
            let field = if RUST_KEYWORDS.contains(&field) { format!("r#{field}") } else { field.to_string() };
            writeln!(rs, "    assert_eq!(offset_of!(crate::{name}, {field}), {offset}, \"offsetof({name}, {field})\");").unwrap();
        }
    }
    if !current.is_empty() {
        rs.push_str("}\n");
    }
    Ok(rs)
}
