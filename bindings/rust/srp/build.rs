//! Gives this package's tests and examples an rpath to the libsrp that srp-sys linked
//! (DEP_SRP_LIB_DIR, from SRP_LIB_DIR or pkg-config), so they run without LD_LIBRARY_PATH, and
//! libsrp's data folder (demo scene, tray scenes, robots) as SRP_CRATE_DATA_DIR, from srp-sys's
//! DEP_SRP_DATA_DIR (SRP_DATA_DIR, else the repository's data/, else the installed
//! <prefix>/share/srp/data of `pkg-config srp`).
fn main() {
    if let Ok(dir) = std::env::var("DEP_SRP_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    }
    let data = std::env::var("DEP_SRP_DATA_DIR").unwrap_or_else(|_| "libsrp-data-not-found".into());
    println!("cargo:rustc-env=SRP_CRATE_DATA_DIR={data}");
}
