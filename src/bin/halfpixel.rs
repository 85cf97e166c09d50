//! `halfpixel`: see [`halfpixel::cli`].

fn main() {
    let code = std::panic::catch_unwind(|| halfpixel::cli::main(std::env::args_os())).unwrap_or(2);
    std::process::exit(code);
}
