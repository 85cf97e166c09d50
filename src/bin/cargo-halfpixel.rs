//! `cargo halfpixel`: lints the current cargo workspace; see
//! [`halfpixel::cli::cargo_main`].

/// Linting allocates many small, short-lived values (syn trees, IR
/// vectors); mimalloc serves them faster than the system allocator.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let code =
        std::panic::catch_unwind(|| halfpixel::cli::cargo_main(std::env::args_os())).unwrap_or(2);
    std::process::exit(code);
}
