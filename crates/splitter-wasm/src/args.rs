//! Arguments from JS, checked by type before anything else.
//!
//! wasm-bindgen's glue converts a JS value to an `f64` parameter with the
//! unary `+` (so `true` is 1 and `"1.4"` is 1.4) and hands a non-string to
//! a `String` parameter's encoder (which can trap). So every exported
//! function takes its numbers and strings as `&JsValue` (typed for
//! TypeScript with `unchecked_param_type`) and reads them here: a value
//! of the wrong type is a JS `TypeError` that names the argument. Values
//! of the right type are then checked by the engine (ranges, NaN), which
//! throws a JS `Error`.
//!
//! A `Pane` argument is taken the same way: wasm-bindgen's glue for a
//! `&Pane` parameter throws a plain `Error` ("expected instance of Pane")
//! before Rust runs, and 0.2.130 has no way to borrow an exported struct
//! from a `JsValue` (its `TryFromJsValue` takes the struct out of the JS
//! object). So [`pane`] asks the value for the pane's hidden handle and
//! converts that fresh object with `TryFromJsValue`, which consumes only
//! the handle.

#[cfg(feature = "physics")]
use crate::pane::PaneHandle;
#[cfg(feature = "physics")]
use splitter::Fracture;
#[cfg(feature = "physics")]
use std::cell::RefCell;
#[cfg(feature = "physics")]
use std::rc::Rc;
#[cfg(feature = "physics")]
use wasm_bindgen::convert::TryFromJsValue;
use wasm_bindgen::JsValue;

/// The name of `Pane`'s hidden getter that hands out its [`PaneHandle`].
#[cfg(feature = "physics")]
const PANE_HANDLE: &str = "__splitterHandle";

/// `value` as a number: a JS number primitive (NaN and the infinities
/// included: the engine rejects those by value).
pub(crate) fn number(what: &str, value: &JsValue) -> Result<f64, JsValue> {
    value
        .as_f64()
        .ok_or_else(|| type_error(what, "a number", value))
}

/// `value` as an optional string: `undefined` or `null` is `None`; a JS
/// string primitive is itself.
pub(crate) fn optional_string(what: &str, value: &JsValue) -> Result<Option<String>, JsValue> {
    if value.is_undefined() || value.is_null() {
        return Ok(None);
    }
    value
        .as_string()
        .map(Some)
        .ok_or_else(|| type_error(what, "a string", value))
}

/// `value` as a live `Pane`: its fracture, shared with it. Anything that is
/// not a `Pane` is a `TypeError` naming the argument; a freed pane is
/// wasm-bindgen's own `Error` ("null pointer passed to rust").
#[cfg(feature = "physics")]
pub(crate) fn pane(what: &str, value: &JsValue) -> Result<Rc<RefCell<Fracture>>, JsValue> {
    let not_a_pane = || type_error(what, "a Pane", value);
    if !value.is_object() {
        return Err(not_a_pane());
    }
    let handle = match js_sys::Reflect::get(value, &JsValue::from_str(PANE_HANDLE)) {
        Ok(handle) => handle,
        // The getter of a freed pane throws; anything else that throws
        // (a proxy's trap) is not a pane.
        Err(e) if class_name(value) == "Pane" => return Err(e),
        Err(_) => return Err(not_a_pane()),
    };
    // Null unless `handle` is a `PaneHandle` (then that fresh object is
    // taken, not the pane).
    PaneHandle::try_from_js_value(handle)
        .map(|h| h.0)
        .map_err(|_| not_a_pane())
}

/// A JS `TypeError`: "`what` must be `expected`, got …".
pub(crate) fn type_error(what: &str, expected: &str, got: &JsValue) -> JsValue {
    js_sys::TypeError::new(&format!("{what} must be {expected}, got {}", describe(got))).into()
}

/// A short description of a JS value for an error message: its type, and
/// the value itself when it is short and safe to show.
fn describe(value: &JsValue) -> String {
    if value.is_undefined() {
        return "undefined".into();
    }
    if value.is_null() {
        return "null".into();
    }
    if let Some(s) = value.as_string() {
        let shown: String = s.chars().take(40).collect();
        return format!("the string '{shown}'");
    }
    if let Some(n) = value.as_f64() {
        return format!("the number {n}");
    }
    if let Some(b) = value.as_bool() {
        return format!("the boolean {b}");
    }
    if value.is_symbol() {
        return "a symbol".into();
    }
    if value.is_bigint() {
        return "a bigint".into();
    }
    if value.is_function() {
        return "a function".into();
    }
    // An object: name its class (a String or Number object is not a
    // primitive string or number).
    let class = class_name(value);
    match class.as_str() {
        "" | "Object" => "an object".into(),
        "String" | "Number" | "Boolean" => {
            format!("a {class} object (pass the primitive value)")
        }
        _ => format!("an object of class {class}"),
    }
}

/// The name of an object's class (its constructor's name), or "" when it
/// has none. Reflect.get catches what a proxy or an object without a
/// prototype would throw.
fn class_name(value: &JsValue) -> String {
    let field = |of: &JsValue, key: &str| js_sys::Reflect::get(of, &JsValue::from_str(key)).ok();
    field(value, "constructor")
        .and_then(|c| field(&c, "name"))
        .and_then(|n| n.as_string())
        .unwrap_or_default()
}
