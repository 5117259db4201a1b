fn main() {
    // A Mac library names itself by a path relative to whoever loads it, not the build
    // folder's; the header keeps room for the packager to rename it after each model.
    if std::env::var("CARGO_CFG_TARGET_VENDOR").as_deref() == Ok("apple") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/ridefmu.dylib");
        println!("cargo:rustc-cdylib-link-arg=-Wl,-headerpad_max_install_names");
    }
}
