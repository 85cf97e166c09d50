// Look-alikes of a crate's signs: what the other files say does not
// make these positions negative, or does not reach them.
mod editor;
mod layout;
mod render;
#[cfg(test)]
mod tests;
