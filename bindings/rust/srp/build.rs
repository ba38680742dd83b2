//! Gives this package's tests and examples an rpath to the libsrp that srp-sys linked
//! (DEP_SRP_LIB_DIR, from SRP_LIB_DIR or pkg-config), so they run without LD_LIBRARY_PATH.
fn main() {
    if let Ok(dir) = std::env::var("DEP_SRP_LIB_DIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{dir}");
    }
}
