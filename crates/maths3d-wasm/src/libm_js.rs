//! On wasm32, the core's f64 functions would link the Rust port of libm into the binary. The
//! JavaScript engine already ships an accurate libm (V8's is fdlibm): these strong symbols route
//! the functions used off the hot paths (hypot, exp, ln, log10) to `Math`, which keeps the
//! `.wasm` small. Sine and cosine are the core's own ([`maths3d::trig`]): a call into JavaScript
//! costs more than the polynomial. `atan2` stays in Rust: its symbol name is taken by the
//! course's own `atan2` export.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Math, js_name = hypot)]
    fn js_hypot(x: f64, y: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = exp)]
    fn js_exp(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log)]
    fn js_log(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log10)]
    fn js_log10(x: f64) -> f64;
}

#[no_mangle]
pub extern "C" fn hypot(x: f64, y: f64) -> f64 {
    js_hypot(x, y)
}

#[no_mangle]
pub extern "C" fn exp(x: f64) -> f64 {
    js_exp(x)
}

#[no_mangle]
pub extern "C" fn log(x: f64) -> f64 {
    js_log(x)
}

#[no_mangle]
pub extern "C" fn log10(x: f64) -> f64 {
    js_log10(x)
}
