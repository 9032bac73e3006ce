//! The wasm-bindgen layer of `maths3d`: numbers and `Float64Array`s in, numbers and
//! `Float64Array`s out, in the layouts of CONVENTIONS.md §2 (quaternions `[w, x, y, z]`,
//! matrices the course's M row-major). Every precondition is checked here; a violation throws
//! a JS `Error` with a French message (see [`check`]). No math is written here.

mod alloc;
mod buffers;
mod check;
mod coords;
mod extras;
mod interpolation;
mod libm_js;
mod rotations;
