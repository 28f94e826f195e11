//! Values between JavaScript and Rust: errors as JS exceptions, the options
//! object, parameters of the wrong type refused with a message (never a trap
//! in the generated glue), results as plain JS objects.

use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::world::OPTION_NAMES;

pub(super) fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// A serde-wasm-bindgen error as a sentence (its Display starts with "Error: ").
pub(super) fn serde_err(e: serde_wasm_bindgen::Error) -> String {
    let s = e.to_string();
    s.strip_prefix("Error: ").unwrap_or(&s).to_string()
}

/// A JS options object as (name, value) pairs, after checking that it is a
/// plain object (not an array, a Map or a class instance, whose entries would
/// be silently ignored) and that every key is an option. `undefined` and
/// `null` values count as absent.
pub(super) fn option_entries(value: &JsValue, context: &str) -> Result<Vec<(String, serde_json::Value)>, JsError> {
    let plain = value.is_object() && {
        let proto = js_sys::Object::get_prototype_of(value);
        proto.is_null() || proto == js_sys::Object::get_prototype_of(&js_sys::Object::new())
    };
    if !plain {
        return Err(JsError::new(&format!("{context}: expected a plain object of options, got {}", describe(value))));
    }
    let object: &js_sys::Object = value.unchecked_ref();
    let mut entries = Vec::new();
    for pair in js_sys::Object::entries(object).iter() {
        let pair: js_sys::Array = pair.unchecked_into();
        let key = pair.get(0).as_string().unwrap_or_default();
        if !OPTION_NAMES.contains(&key.as_str()) {
            return Err(js_err(format!("{context}: {}", crate::world::OptionError::Unknown { name: crate::error::clip(&key).to_string() })));
        }
        let v = pair.get(1);
        if v.is_undefined() || v.is_null() {
            continue;
        }
        let v: serde_json::Value = serde_wasm_bindgen::from_value(v).map_err(|e| js_err(format!("{context}: option '{key}': {}", serde_err(e))))?;
        entries.push((key, v));
    }
    Ok(entries)
}

/// A string parameter of a method: anything else is refused with a TypeError-like message.
pub(super) fn string_param(value: &JsValue, what: &str) -> Result<String, JsError> {
    value.as_string().ok_or_else(|| JsError::new(&format!("{what} must be a string, got {}", describe(value))))
}

pub(super) fn describe(value: &JsValue) -> String {
    value.js_typeof().as_string().unwrap_or_else(|| "?".to_string())
}

// The options interface comes from the options table (crate::world::options).
pub(super) fn json_kind(v: &serde_json::Value) -> &'static str {
    match v {
        serde_json::Value::Null => "null",
        serde_json::Value::Bool(_) => "a boolean",
        serde_json::Value::Number(_) => "a number",
        serde_json::Value::String(_) => "a string",
        serde_json::Value::Array(_) => "an array",
        serde_json::Value::Object(_) => "an object",
    }
}

pub(super) fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    // json_compatible: None becomes null, maps become plain objects.
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(js_err)
}


/// A whole-number parameter (a count) in `0..=max`: a JS number without a
/// fractional part. NaN, strings, 1.9 or 2**32 + 5 are refused, not truncated.
pub(super) fn count_param(value: &JsValue, what: &str, max: usize) -> Result<usize, JsError> {
    let Some(x) = value.as_f64() else {
        return Err(JsError::new(&format!("{what} must be a number, got {}", describe(value))));
    };
    if !(x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= max as f64) {
        return Err(JsError::new(&format!("{what} must be a whole number in 0..={max}, got {x}")));
    }
    Ok(x as usize)
}

/// A finite number parameter.
pub(super) fn number_param(value: &JsValue, what: &str) -> Result<f64, JsError> {
    match value.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(x) => Err(JsError::new(&format!("{what} must be a finite number, got {x}"))),
        None => Err(JsError::new(&format!("{what} must be a number, got {}", describe(value)))),
    }
}
