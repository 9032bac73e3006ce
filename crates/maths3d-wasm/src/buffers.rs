//! Zero-copy batches: a `Float64Buffer` lives in the wasm memory, JavaScript reads and writes it
//! through a `Float64Array` view (`new Float64Array(memory.buffer, buf.ptr, buf.length)`, where
//! `memory` is the `memory` export returned by `init`/`initSync`),
//! and the `…Into` functions work on buffers in place, without copying anything across the
//! boundary. A widget that animates thousands of elements keeps its data there.
//!
//! Views must be recreated after the memory grows (their `buffer` is then detached); the
//! site's core loader does it.

use crate::check::{Call, Code};
use maths3d::batch;
use wasm_bindgen::prelude::*;

/// A block of f64 owned by the wasm module.
#[wasm_bindgen(js_name = Float64Buffer)]
pub struct Buffer {
    data: Vec<f64>,
}

#[wasm_bindgen(js_class = Float64Buffer)]
impl Buffer {
    /// A buffer of `length` zeros (at most 2²⁴ numbers).
    #[wasm_bindgen(constructor)]
    pub fn new(length: f64) -> Buffer {
        let n = Call("Float64Buffer").count("length", length, 0, 1 << 24);
        Buffer {
            data: vec![0.0; n as usize],
        }
    }

    /// Byte offset of the first number in the wasm memory.
    #[wasm_bindgen(getter)]
    pub fn ptr(&self) -> u32 {
        self.data.as_ptr() as u32
    }

    /// Number of f64 in the buffer.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> u32 {
        self.data.len() as u32
    }
}

/// out[i] = a[i]·b[i] for every quaternion of the buffers (all the same length).
#[wasm_bindgen(js_name = quatMultiplyInto)]
pub fn quat_multiply_into(a: &Buffer, b: &Buffer, out: &mut Buffer) {
    let c = Call("quatMultiplyInto");
    let n = c.groups("a", &a.data, 4, "[w, x, y, z]");
    let m = c.groups("b", &b.data, 4, "[w, x, y, z]");
    if n != m {
        c.fail("b", Code::CountMismatch, n as f64, m as f64, "a");
    }
    c.out_length("out", out.data.len(), n * 4);
    batch::quat_multiply(&a.data, &b.data, &mut out.data);
}

/// out = q = h·p·b for every Euler triple of `eulers`.
#[wasm_bindgen(js_name = eulerToQuaternionInto)]
pub fn euler_to_quaternion_into(eulers: &Buffer, out: &mut Buffer) {
    let c = Call("eulerToQuaternionInto");
    let n = c.groups("eulers", &eulers.data, 3, "[h, p, b]");
    c.out_length("out", out.data.len(), n * 4);
    batch::euler_to_quaternion_many(&eulers.data, &mut out.data);
}

/// Fills `out` with `out.length / 4` slerp samples along one arc, t = i / (n − 1).
#[wasm_bindgen(js_name = slerpSamplesInto)]
pub fn slerp_samples_into(q0: &[f64], q1: &[f64], long_way: bool, out: &mut Buffer) {
    let c = Call("slerpSamplesInto");
    let (q0, q1) = (c.rotation_quat("q0", q0), c.rotation_quat("q1", q1));
    if out.data.len() % 4 != 0 {
        c.fail("out", Code::LengthNotMultiple, 4.0, 0.0, "");
    }
    batch::slerp_samples(q0, q1, long_way, &mut out.data);
}

/// out[i] = v rotated by quats[i] (3 numbers per quaternion).
#[wasm_bindgen(js_name = rotateVectorInto)]
pub fn rotate_vector_into(quats: &Buffer, v: &[f64], out: &mut Buffer) {
    let c = Call("rotateVectorInto");
    let n = c.rotation_quats("quats", &quats.data);
    let v = c.vec3("v", v);
    c.out_length("out", out.data.len(), n * 3);
    batch::rotate_vector_by_each(&quats.data, v, &mut out.data);
}
