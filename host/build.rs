//! Build script of the host: compiles the C shim `csrc/logger.c` (the variadic FMI 2.0 logger
//! callback, which stable Rust cannot define) with the `cc` crate.

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new().file("csrc/logger.c").warnings(true).compile("seedsim_logger");
}
