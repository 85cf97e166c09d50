//! `cargo halfpixel`: lints the current cargo workspace; see
//! [`halfpixel::cli::cargo_main`].

fn main() {
    let code =
        std::panic::catch_unwind(|| halfpixel::cli::cargo_main(std::env::args_os())).unwrap_or(2);
    std::process::exit(code);
}
