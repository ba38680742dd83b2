//! Gives this package's tests and examples an rpath to the libsrp that srp-sys linked
//! (DEP_SRP_LIB_DIR, from SRP_LIB_DIR or pkg-config), so they run without LD_LIBRARY_PATH, and the
//! folder of libsrp's data files (demo scene, tray scenes, robots) as SRP_CRATE_DATA_DIR: SRP_DATA_DIR
//! when set, else the repository's data/ when this crate sits in it (CARGO_MANIFEST_DIR/../../../data),
//! else the installed <prefix>/share/srp/data that `pkg-config --variable=pkgdatadir srp` names.
use std::env;
use std::path::PathBuf;
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-env-changed=SRP_DATA_DIR");
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
    if let Ok(dir) = env::var("DEP_SRP_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    }
    println!("cargo:rustc-env=SRP_CRATE_DATA_DIR={}", data_dir().display());
}

fn data_dir() -> PathBuf {
    if let Some(d) = env::var_os("SRP_DATA_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
    let repo = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap()).join("../../../data");
    if repo.join("demo_scene.json").is_file() {
        return repo;
    }
    let installed = Command::new("pkg-config").args(["--variable=pkgdatadir", "srp"]).output().ok().and_then(|o| {
        let s = String::from_utf8(o.stdout).ok()?.trim().to_string();
        (o.status.success() && !s.is_empty()).then(|| PathBuf::from(s).join("data"))
    });
    match installed {
        Some(d) => d,
        None => {
            println!("cargo:warning=libsrp's data not found (set SRP_DATA_DIR, or install libsrp with pkg-config)");
            repo
        }
    }
}
