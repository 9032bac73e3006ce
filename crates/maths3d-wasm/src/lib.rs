//! The wasm-bindgen layer of `maths3d`: numbers and `Float64Array`s in, numbers and
//! `Float64Array`s out, in the layouts of CONVENTIONS.md §2 (quaternions `[w, x, y, z]`,
//! matrices the course's M row-major). Every argument and every precondition is checked here,
//! and every result is checked finite; a violation is returned to the glue, which throws it as a
//! JS `Error` with a French message and the reason as data (see [`check`]). Nothing is thrown
//! through Rust frames, so no rejected call can leave the module in a bad state. No math is
//! written here.

mod alloc;
mod buffers;
mod check;
mod coords;
mod extras;
mod interpolation;
mod libm_js;
mod rotations;
