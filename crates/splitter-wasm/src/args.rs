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

use wasm_bindgen::JsValue;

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

/// A JS `TypeError`: "`what` must be `expected`, got …".
fn type_error(what: &str, expected: &str, got: &JsValue) -> JsValue {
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
    // primitive string or number). Reflect.get catches what a proxy or
    // an object without a prototype would throw.
    let field = |of: &JsValue, key: &str| js_sys::Reflect::get(of, &JsValue::from_str(key)).ok();
    let class = field(value, "constructor")
        .and_then(|c| field(&c, "name"))
        .and_then(|n| n.as_string())
        .unwrap_or_default();
    match class.as_str() {
        "" | "Object" => "an object".into(),
        "String" | "Number" | "Boolean" => {
            format!("a {class} object (pass the primitive value)")
        }
        _ => format!("an object of class {class}"),
    }
}
