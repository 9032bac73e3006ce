//! Zero-copy batches: a `Float64Buffer` lives in the wasm memory, JavaScript reads and writes it
//! through a `Float64Array` view (`new Float64Array(memory.buffer, buf.ptr, buf.length)`, where
//! `memory` is the `memory` export returned by `init`/`initSync`),
//! and the `…Into` functions work on buffers in place, without copying anything across the
//! boundary. A widget that animates thousands of elements keeps its data there.
//!
//! Views must be recreated after the memory grows (their `buffer` is then detached); the
//! site's core loader does it.
//!
//! The functions take their buffers as JS values and check them here: a value that is not a
//! live `Float64Buffer` (another object, `null`, a buffer already freed) or an output buffer
//! that is also an input is refused with a French error, before anything is borrowed or
//! written. A result that is not finite is reported once `out` is written.

use crate::check::{Arr, Buf, Call, Code, Flag, Num, Res};
use core::sync::atomic::{AtomicBool, Ordering::Relaxed};
use maths3d::batch;
use wasm_bindgen::__rt::{Ref, RefMut, WasmRefCell};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(module = "/js/errors.js")]
extern "C" {
    /// The handle of a live `Float64Buffer` of this module (its `__wbg_ptr`), 0 for any other
    /// value: a look-alike `{ __wbg_ptr: 8 }` is not one (`instanceof` the module's class).
    #[wasm_bindgen(js_name = bufferHandle)]
    fn buffer_handle(value: &JsValue) -> u32;
    /// Tells `js/errors.js` the module's `Float64Buffer` class, from an instance (it frees it).
    #[wasm_bindgen(js_name = bufferClass)]
    fn buffer_class(probe: JsValue);
}

/// Whether `js/errors.js` knows the class yet (single thread: see `check::Pending`).
static KNOWN: AtomicBool = AtomicBool::new(false);

/// A block of f64 owned by the wasm module.
#[wasm_bindgen(js_name = Float64Buffer)]
pub struct Buffer {
    data: Vec<f64>,
}

#[wasm_bindgen(js_class = Float64Buffer)]
impl Buffer {
    /// A buffer of `length` zeros (at most 2²⁴ numbers).
    #[wasm_bindgen(constructor)]
    pub fn new(length: &Num) -> Res<Buffer> {
        let c = Call("Float64Buffer");
        let n = c.count("length", length, 0, 1 << 24);
        c.done()?;
        // before the first buffer exists, errors.js learns its class, so that no other object
        // passes for one
        if !KNOWN.swap(true, Relaxed) {
            buffer_class(Buffer { data: Vec::new() }.into());
        }
        let data = c.zeros(n as usize)?.into_vec();
        Ok(Buffer { data })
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

/// The cell wasm-bindgen keeps a live `Float64Buffer` in (the object's handle points to it).
fn cell<'a>(c: Call, arg: &str, v: &'a JsValue) -> Res<&'a WasmRefCell<Buffer>> {
    match buffer_handle(v) {
        0 => Err(c.refuse(arg, Code::NotABuffer, 0.0, v)),
        // SAFETY: a non-zero handle of a live Float64Buffer is the pointer wasm-bindgen made
        // with `Rc::into_raw` of its `WasmRefCell<Buffer>`; it stays valid while `v` lives.
        p => Ok(unsafe { &*(p as usize as *const WasmRefCell<Buffer>) }),
    }
}

/// An input buffer, borrowed for reading.
fn input<'a>(c: Call, arg: &str, v: &'a JsValue) -> Res<Ref<'a, Buffer>> {
    Ok(cell(c, arg, v)?.borrow())
}

/// The output buffer, borrowed for writing once checked to be none of the `inputs`.
fn output<'a>(c: Call, v: &'a JsValue, inputs: &[(&str, &JsValue)]) -> Res<RefMut<'a, Buffer>> {
    let out = cell(c, "out", v)?;
    for (name, i) in inputs {
        if buffer_handle(i) == buffer_handle(v) {
            return Err(c.fail("out", Code::SameBuffer, 0.0, 0.0, name));
        }
    }
    Ok(out.borrow_mut())
}

/// out[i] = a[i]·b[i] for every quaternion of the buffers (all the same length).
#[wasm_bindgen(js_name = quatMultiplyInto)]
pub fn quat_multiply_into(a: &Buf, b: &Buf, out: &Buf) -> Res<()> {
    let c = Call("quatMultiplyInto");
    let (ra, rb) = (input(c, "a", a)?, input(c, "b", b)?);
    let n = c.groups("a", &ra.data, 4, "[w, x, y, z]")?;
    let m = c.groups("b", &rb.data, 4, "[w, x, y, z]")?;
    if n != m {
        return Err(c.fail("b", Code::CountMismatch, n as f64, m as f64, "a"));
    }
    let mut o = output(c, out, &[("a", &**a), ("b", &**b)])?;
    c.out_length("out", o.data.len(), n * 4)?;
    batch::quat_multiply(&ra.data, &rb.data, &mut o.data);
    c.results(&o.data)
}

/// out = q = h·p·b for every Euler triple of `eulers`.
#[wasm_bindgen(js_name = eulerToQuaternionInto)]
pub fn euler_to_quaternion_into(eulers: &Buf, out: &Buf) -> Res<()> {
    let c = Call("eulerToQuaternionInto");
    let e = input(c, "eulers", eulers)?;
    let n = c.groups("eulers", &e.data, 3, "[h, p, b]")?;
    let mut o = output(c, out, &[("eulers", &**eulers)])?;
    c.out_length("out", o.data.len(), n * 4)?;
    batch::euler_to_quaternion_many(&e.data, &mut o.data);
    c.results(&o.data)
}

/// Fills `out` with `out.length / 4` samples along one arc, t = i / (n − 1): slerp (the long
/// way if `longWay`), or when `normalized` nlerp, each sample equal to `nlerp(q0, q1, t)`, the
/// short way (`longWay` is then checked but has no effect).
#[wasm_bindgen(js_name = slerpSamplesInto)]
pub fn slerp_samples_into(
    q0: &Arr,
    q1: &Arr,
    long_way: &Flag,
    normalized: &Flag,
    out: &Buf,
) -> Res<()> {
    let c = Call("slerpSamplesInto");
    let (q0, q1) = (c.rotation_quat("q0", q0), c.rotation_quat("q1", q1));
    let long_way = c.flag("longWay", long_way);
    let normalized = c.flag("normalized", normalized);
    c.done()?;
    let mut o = output(c, out, &[])?;
    if o.data.len() % 4 != 0 {
        return Err(c.fail("out", Code::LengthNotMultiple, 4.0, 0.0, ""));
    }
    batch::slerp_samples(q0, q1, long_way, normalized, &mut o.data);
    c.results(&o.data)
}

/// out[i] = v rotated by quats[i] (3 numbers per quaternion).
#[wasm_bindgen(js_name = rotateVectorInto)]
pub fn rotate_vector_into(quats: &Buf, v: &Arr, out: &Buf) -> Res<()> {
    let c = Call("rotateVectorInto");
    let q = input(c, "quats", quats)?;
    let n = c.rotation_quats("quats", &q.data)?;
    let v = c.vec3("v", v);
    c.done()?;
    let mut o = output(c, out, &[("quats", &**quats)])?;
    c.out_length("out", o.data.len(), n * 3)?;
    batch::rotate_vector_by_each(&q.data, v, &mut o.data);
    c.results(&o.data)
}
