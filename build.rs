// The FMU loader's logger callback must be a C-variadic function, which stable Rust cannot
// define: a few lines of C format the message and hand it to Rust.
fn main() {
    println!("cargo:rerun-if-changed=src/loader/logger.c");
    cc::Build::new().file("src/loader/logger.c").compile("ridefmu_logger");
}
