//! Checks the arguments at the boundary, and the results. A violation is returned as a JS
//! `Error` whose French message names the function, the argument and the reason, e.g.
//! `quatMultiply : « a » doit contenir 4 nombres [w, x, y, z], il en contient 3.`
//!
//! Errors leave Rust by returning (`Result<T, JsValue>`, thrown by wasm-bindgen's glue once the
//! call has returned): every destructor runs, the wasm stack pointer is restored and nothing
//! stays borrowed, however many calls are rejected. The checks of the arguments record the
//! call's first error rather than return it (see [`Call`]), which keeps each export small.
//!
//! Rust reports the reason as a [`Code`] and up to two numbers; `js/errors.js` writes the
//! sentence and builds the `Error` (with the fields `func`, `arg`, `code`, `a`, `b`, `detail`).
//! The `.wasm` thus carries no message text and no formatting code. The JS values are read
//! here too: a number must be a JS number, an array an `Array` or typed array of numbers, a
//! text a string, a flag a boolean; nothing is coerced (`null`, `"1"`, `[]` are refused).

use core::cell::UnsafeCell;
use glam::{DMat3, DQuat, DVec3};
use maths3d::error::{MathError, ROTATION_TOLERANCE};
use maths3d::{matrix, quaternion};
use std::alloc::{alloc_zeroed, Layout};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(module = "/js/errors.js")]
extern "C" {
    /// Builds (does not throw) the French `Error`; `value` is the JS value refused, if any.
    #[wasm_bindgen(js_name = error)]
    fn build(
        func: &str,
        arg: &str,
        code: u32,
        a: f64,
        b: f64,
        detail: &str,
        value: &JsValue,
    ) -> JsValue;
    /// Copies an array of numbers into `out` if it fits; returns its length, NaN when `value`
    /// is not an array, −(i + 1) when entry i is not a number, −∞ when reading it throws (it
    /// never throws: see `js/errors.js`).
    #[wasm_bindgen(js_name = readNumbers)]
    fn read_numbers(value: &JsValue, out: &mut [f64]) -> f64;
    /// `value` if it is a JS number, NaN otherwise (one call, the result in a register).
    #[wasm_bindgen(js_name = numberOf)]
    fn number_of(value: &JsValue) -> f64;
}

#[wasm_bindgen]
extern "C" {
    /// A JS value where a number is expected (read by [`Call::num`]).
    #[wasm_bindgen(typescript_type = "number")]
    pub type Num;
    /// A JS value where an array of numbers is expected (read by [`Call::array`]).
    #[wasm_bindgen(typescript_type = "Float64Array | number[]")]
    pub type Arr;
    /// A JS value where a boolean is expected (read by [`Call::flag`]).
    #[wasm_bindgen(typescript_type = "boolean")]
    pub type Flag;
    /// A JS value where a string is expected (read by [`Call::text`]).
    #[wasm_bindgen(typescript_type = "string")]
    pub type Text;
    /// A JS value where a `Float64Buffer` is expected (read by `buffers::cell`).
    #[wasm_bindgen(typescript_type = "Float64Buffer")]
    pub type Buf;
}

/// The numbers a call returns, as the `Float64Array` wasm-bindgen makes of them.
pub type Floats = Box<[f64]>;

/// What a call returns: the value, or the French `Error` to throw.
pub type Res<T> = Result<T, JsValue>;

/// The reasons, as `js/errors.js` numbers them.
#[derive(Clone, Copy)]
#[repr(u32)]
pub enum Code {
    NotFinite = 1,
    WrongLength = 2,
    NonFiniteEntry = 3,
    ZeroQuaternion = 4,
    ZeroVector = 5,
    ZeroMatrix = 6,
    Reflection = 7,
    NotOrthonormal = 8,
    NotMultiple = 9,
    ZeroQuaternionInGroup = 10,
    NotIntegerInRange = 11,
    CountMismatch = 12,
    OutLength = 13,
    ParallelRows = 14,
    ExpOverflow = 15,
    Parse = 16,
    LengthNotMultiple = 17,
    NotANumber = 19,
    NotAnArray = 20,
    NotANumberEntry = 21,
    NotABuffer = 22,
    SameBuffer = 23,
    NotAString = 24,
    NotABoolean = 25,
    TooLong = 26,
    ResultNotFinite = 27,
    OutOfMemory = 28,
    HalfOpenRange = 29,
    /// Reading the JS value threw (a Proxy, a getter): `js/errors.js` caught it.
    Unreadable = 30,
}

/// The first error of the call in progress, kept until the call returns (the module runs on
/// one thread, and no export is re-entered during a call). No JS exception crosses a call:
/// the imports of `js/errors.js` catch what reading a value throws and report it (code 30), so
/// every call that records an error reaches the `done` that takes it.
struct Pending(UnsafeCell<Option<JsValue>>);

// SAFETY: wasm32-unknown-unknown without the atomics feature runs on a single thread.
unsafe impl Sync for Pending {}

static PENDING: Pending = Pending(UnsafeCell::new(None));

/// The function being called, for the messages.
///
/// The argument checks (`num`, `array`, `quat`…) never stop the call: a bad argument records
/// the call's first error and reads as a harmless stand-in (0, the identity, the minimum), so
/// that the export runs on to its end without a branch per argument, where
/// [`Call::out`]/[`Call::scalar`]/[`Call::done`] return the recorded error. `fail` and the
/// `Res` checks return at once, with the first error of the call.
#[derive(Clone, Copy)]
pub struct Call(pub &'static str);

impl Call {
    /// Records `e` unless the call already has an error.
    #[cold]
    #[inline(never)]
    fn note(self, e: JsValue) {
        // SAFETY: single thread, and no reference to PENDING outlives these functions.
        let p = unsafe { &mut *PENDING.0.get() };
        if p.is_none() {
            *p = Some(e);
        }
    }

    /// The first error of the call, if any (the call's record is cleared).
    #[inline(never)]
    pub fn done(self) -> Res<()> {
        // SAFETY: as in `note`.
        match unsafe { (*PENDING.0.get()).take() } {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// The first error of the call: the one recorded, or else `e`.
    #[cold]
    #[inline(never)]
    fn first(self, e: JsValue) -> JsValue {
        self.note(e);
        self.done().err().unwrap_or(JsValue::UNDEFINED)
    }

    /// The French error `fn : « arg » <reason>.` (or an earlier error of the same call).
    #[cold]
    #[inline(never)]
    pub fn fail(self, arg: &str, code: Code, a: f64, b: f64, detail: &str) -> JsValue {
        self.first(self.error(arg, code, a, b, detail))
    }

    /// The French `Error` object for this call (built by js/errors.js, not thrown).
    fn error(self, arg: &str, code: Code, a: f64, b: f64, detail: &str) -> JsValue {
        build(self.0, arg, code as u32, a, b, detail, &JsValue::UNDEFINED)
    }

    /// The French error for a JS value of the wrong kind (the message describes `value`).
    #[cold]
    #[inline(never)]
    pub fn refuse(self, arg: &str, code: Code, a: f64, value: &JsValue) -> JsValue {
        self.first(build(self.0, arg, code as u32, a, 0.0, "", value))
    }

    /// Records the French error for a JS value of the wrong kind.
    #[cold]
    #[inline(never)]
    fn refuse_soft(self, arg: &str, code: Code, a: f64, value: &JsValue) {
        self.note(build(self.0, arg, code as u32, a, 0.0, "", value));
    }

    /// Records the French error `fn : « arg » <reason>.`
    #[cold]
    #[inline(never)]
    fn fail_soft(self, arg: &str, code: Code, a: f64, b: f64, detail: &str) {
        self.note(self.error(arg, code, a, b, detail));
    }

    /// The French error for a violated precondition of the core.
    #[cold]
    #[inline(never)]
    pub fn math(self, arg: &str, e: MathError) -> JsValue {
        let (code, a, b) = match e {
            MathError::ZeroQuaternion => (Code::ZeroQuaternion, 0.0, 0.0),
            MathError::ZeroVector => (Code::ZeroVector, 0.0, 0.0),
            MathError::ZeroMatrix => (Code::ZeroMatrix, 0.0, 0.0),
            MathError::Reflection { determinant } => (Code::Reflection, determinant, 0.0),
            MathError::NotOrthonormal { error } => {
                (Code::NotOrthonormal, error, ROTATION_TOLERANCE)
            }
        };
        self.fail(arg, code, a, b, "")
    }

    /// A finite JS number (not a string, `null`, a BigInt…); 0 when refused.
    #[inline(never)]
    pub fn num(self, arg: &str, v: &Num) -> f64 {
        let x = number_of(v);
        if x.is_finite() {
            return x;
        }
        self.not_finite(arg, v);
        0.0
    }

    /// Records why `v` is not a finite number.
    #[cold]
    #[inline(never)]
    fn not_finite(self, arg: &str, v: &JsValue) {
        match v.as_f64() {
            Some(x) => self.fail_soft(arg, Code::NotFinite, x, 0.0, ""),
            None => self.refuse_soft(arg, Code::NotANumber, 0.0, v),
        }
    }

    /// A JS boolean; false when refused.
    #[inline(never)]
    pub fn flag(self, arg: &str, v: &Flag) -> bool {
        v.as_bool().unwrap_or_else(|| {
            self.refuse_soft(arg, Code::NotABoolean, 0.0, v);
            false
        })
    }

    /// A JS string of at most `max` characters; empty when refused.
    #[inline(never)]
    pub fn text(self, arg: &str, v: &Text, max: usize) -> String {
        let Some(s) = v.as_string() else {
            self.refuse_soft(arg, Code::NotAString, 0.0, v);
            return String::new();
        };
        // characters: the bytes that do not continue a UTF-8 sequence
        let n = s.bytes().filter(|b| b & 0xc0 != 0x80).count();
        if n > max {
            self.fail_soft(arg, Code::TooLong, n as f64, max as f64, "");
            return String::new();
        }
        s
    }

    /// Every entry finite (records the error otherwise).
    #[inline(never)]
    fn finite(self, arg: &str, a: &[f64]) -> bool {
        match a.iter().position(|x| !x.is_finite()) {
            Some(i) => {
                self.fail_soft(arg, Code::NonFiniteEntry, i as f64, a[i], "");
                false
            }
            None => true,
        }
    }

    /// Reads an array of at most `out.len()` finite JS numbers into `out`; returns its length,
    /// or `None` (error recorded) when it is not one.
    #[inline(never)]
    fn read(self, arg: &str, v: &JsValue, out: &mut [f64], layout: &str) -> Option<usize> {
        let n = read_numbers(v, out);
        if n.is_nan() {
            self.refuse_soft(arg, Code::NotAnArray, 0.0, v);
        } else if n == f64::NEG_INFINITY {
            self.fail_soft(arg, Code::Unreadable, 0.0, 0.0, "");
        } else if n < 0.0 {
            self.refuse_soft(arg, Code::NotANumberEntry, -n - 1.0, v);
        } else if n > out.len() as f64 {
            self.fail_soft(arg, Code::WrongLength, out.len() as f64, n, layout);
        } else if let Some(read) = out.get(..n as usize) {
            if self.finite(arg, read) {
                return Some(read.len());
            }
        }
        None
    }

    /// Exactly N finite numbers, laid out as `layout` says (for the message); `or` when
    /// refused.
    #[inline(never)]
    pub fn array<const N: usize>(
        self,
        arg: &str,
        v: &JsValue,
        layout: &str,
        or: [f64; N],
    ) -> [f64; N] {
        let mut out = [0.0; N];
        match self.read(arg, v, &mut out, layout) {
            Some(n) if n == N => out,
            Some(n) => {
                self.fail_soft(arg, Code::WrongLength, N as f64, n as f64, layout);
                or
            }
            None => or,
        }
    }

    /// 3 or 4 finite numbers: `[x, y, z]` as `[0, x, y, z]`, or `[w, x, y, z]`; 0 when refused.
    pub fn vec_or_quat(self, arg: &str, v: &JsValue, layout: &str) -> DQuat {
        let mut out = [0.0; 4];
        match self.read(arg, v, &mut out, layout) {
            Some(3) => DQuat::from_xyzw(out[0], out[1], out[2], 0.0),
            Some(4) => quaternion::from_wxyz(out),
            Some(n) => {
                self.fail_soft(arg, Code::WrongLength, 4.0, n as f64, layout);
                DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)
            }
            None => DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        }
    }

    /// A vector `[x, y, z]`; x̂ when refused.
    pub fn vec3(self, arg: &str, v: &JsValue) -> DVec3 {
        DVec3::from_array(self.array::<3>(arg, v, "[x, y, z]", [1.0, 0.0, 0.0]))
    }

    /// A non-zero vector; x̂ when refused.
    #[inline(never)]
    pub fn direction(self, arg: &str, v: &JsValue) -> DVec3 {
        let d = self.vec3(arg, v);
        if d.length_squared() == 0.0 {
            self.note(self.math(arg, MathError::ZeroVector));
            return DVec3::X;
        }
        d
    }

    /// Any quaternion `[w, x, y, z]` of finite numbers; the identity when refused.
    pub fn quat(self, arg: &str, v: &JsValue) -> DQuat {
        quaternion::from_wxyz(self.array::<4>(arg, v, "[w, x, y, z]", [1.0, 0.0, 0.0, 0.0]))
    }

    /// A quaternion that stands for a rotation: non-zero (it is normalized where used); the
    /// identity when refused.
    #[inline(never)]
    pub fn rotation_quat(self, arg: &str, v: &JsValue) -> DQuat {
        let q = self.quat(arg, v);
        match quaternion::check_nonzero(q) {
            Ok(()) => q,
            Err(e) => {
                self.note(self.math(arg, e));
                DQuat::IDENTITY
            }
        }
    }

    /// Any 3×3 matrix of finite numbers: the course's M row-major, as glam's R; the identity
    /// when refused.
    #[inline(never)]
    pub fn matrix(self, arg: &str, v: &JsValue) -> DMat3 {
        let layout = "[m11, m12, m13, m21, …, m33] (ligne par ligne)";
        let id = matrix::to_row_major(DMat3::IDENTITY);
        matrix::from_row_major(self.array::<9>(arg, v, layout, id))
    }

    /// A rotation matrix; the identity when refused.
    #[inline(never)]
    pub fn rotation_matrix(self, arg: &str, v: &JsValue) -> DMat3 {
        let r = self.matrix(arg, v);
        match matrix::check_rotation(r) {
            Ok(()) => r,
            Err(e) => {
                self.note(self.math(arg, e));
                DMat3::IDENTITY
            }
        }
    }

    /// A flat array of groups of `k` finite numbers; returns the number of groups.
    #[inline(never)]
    pub fn groups(self, arg: &str, a: &[f64], k: usize, layout: &str) -> Res<usize> {
        if a.len() % k != 0 {
            let e = self.fail(arg, Code::NotMultiple, k as f64, a.len() as f64, layout);
            return Err(e);
        }
        self.finite(arg, a);
        self.done()?;
        Ok(a.len() / k)
    }

    /// Groups of 4 that are all non-zero quaternions.
    #[inline(never)]
    pub fn rotation_quats(self, arg: &str, a: &[f64]) -> Res<usize> {
        let n = self.groups(arg, a, 4, "[w, x, y, z]")?;
        if let Some(i) = a.chunks_exact(4).position(|q| q.iter().all(|&x| x == 0.0)) {
            return Err(self.fail(arg, Code::ZeroQuaternionInGroup, i as f64, 0.0, ""));
        }
        Ok(n)
    }

    /// A whole number between `min` and `max`; `min` when refused.
    #[inline(never)]
    pub fn count(self, arg: &str, v: &Num, min: u32, max: u32) -> u32 {
        let n = self.num(arg, v);
        if n.fract() != 0.0 || n < min as f64 || n > max as f64 {
            self.fail_soft(arg, Code::NotIntegerInRange, min as f64, max as f64, "");
            return min;
        }
        n as u32
    }

    /// An output buffer of exactly `expected` numbers.
    #[inline(never)]
    pub fn out_length(self, arg: &str, actual: usize, expected: usize) -> Res<()> {
        if actual != expected {
            return Err(self.fail(arg, Code::OutLength, expected as f64, actual as f64, ""));
        }
        Ok(())
    }

    /// The call's first error if any; else every number of the result finite, or the error
    /// that says the result is out of the representable range (index of the first
    /// non-finite entry, and its value).
    #[inline(never)]
    pub fn results(self, r: &[f64]) -> Res<()> {
        self.done()?;
        match r.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(self.fail("", Code::ResultNotFinite, i as f64, r[i], "")),
            None => Ok(()),
        }
    }

    /// A number result, checked as [`Call::results`] says.
    pub fn scalar(self, x: f64) -> Res<f64> {
        self.results(&[x])?;
        Ok(x)
    }

    /// A block of `n` zeros, or the error that the memory is exhausted (allocated by hand:
    /// `vec!` and `to_vec` would bring in the panic of a failed allocation).
    #[inline(never)]
    pub fn zeros(self, n: usize) -> Res<Floats> {
        let Ok(layout) = Layout::array::<f64>(n) else {
            return Err(self.fail("", Code::OutOfMemory, 0.0, 0.0, ""));
        };
        if layout.size() == 0 {
            return Ok(Floats::default());
        }
        // SAFETY: the layout has a non-zero size; zeros are valid f64; the Box frees the block
        // with the layout of `[f64]` of this length, the one allocated.
        unsafe {
            let p = alloc_zeroed(layout) as *mut f64;
            if p.is_null() {
                return Err(self.fail("", Code::OutOfMemory, 0.0, 0.0, ""));
            }
            Ok(Box::from_raw(core::ptr::slice_from_raw_parts_mut(p, n)))
        }
    }

    /// A result computed in place, checked as [`Call::results`] says.
    pub fn checked(self, r: Floats) -> Res<Floats> {
        self.results(&r)?;
        Ok(r)
    }

    /// A fixed-size result, checked as [`Call::results`] says.
    pub fn out<const N: usize>(self, a: [f64; N]) -> Res<Floats> {
        self.many(&a)
    }

    /// A result of any length, checked as [`Call::results`] says, copied.
    #[inline(never)]
    pub fn many(self, r: &[f64]) -> Res<Floats> {
        self.results(r)?;
        let mut b = self.zeros(r.len())?;
        for (o, x) in b.iter_mut().zip(r) {
            *o = *x;
        }
        Ok(b)
    }
}
