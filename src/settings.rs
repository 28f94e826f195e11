//! Settings structs as plain data with serde: the field names are the names
//! users type (`ptsc run --set kick.gamma=0.5`, a TOML or JSON file), and each
//! number's range is written on its field as a serde deserializer
//! (`#[serde(deserialize_with = "settings::nonneg")]`), so that a name and its
//! rule exist once. [`validate`] checks a whole struct by a round trip through
//! [`serde_json::Value`] (exact for f64: no text in between); [`set`] changes
//! one number by its dotted path the same way.

use serde::de::{DeserializeOwned, Error as _};
use serde::{Deserialize, Deserializer, Serialize};
use thiserror::Error;

/// A setting that does not exist or is out of its range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SettingsError {
    #[error("{what} setting {setting}: {message}")]
    Invalid { what: &'static str, setting: String, message: String },
    #[error("unknown setting '{setting}'; the {what} settings are: {known}")]
    Unknown { what: &'static str, setting: String, known: String },
    #[error("{what} setting {setting} is not a number")]
    NotANumber { what: &'static str, setting: String },
}

// A non-finite f64 becomes `null` in a `serde_json::Value`, hence the Option.
fn number<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Option::<f64>::deserialize(d)?.ok_or_else(|| D::Error::custom("must be a finite number"))
}

/// Any finite number.
pub fn finite<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    number(d)
}

/// A finite number ≥ 0.
pub fn nonneg<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    let x = number(d)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(D::Error::custom(format!("must be finite and ≥ 0, got {x}")))
    }
}

/// A finite number > 0.
pub fn positive<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    let x = number(d)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(D::Error::custom(format!("must be finite and > 0, got {x}")))
    }
}

/// Checks every field's range: `s` serialized and read back, the first
/// failure named by its dotted path. `what` names the struct in messages.
pub fn validate<T: Serialize + DeserializeOwned>(what: &'static str, s: &T) -> Result<(), SettingsError> {
    let value = serde_json::to_value(s).map_err(|e| SettingsError::Invalid { what, setting: String::new(), message: e.to_string() })?;
    from_value::<T>(what, value).map(|_| ())
}

fn from_value<T: DeserializeOwned>(what: &'static str, value: serde_json::Value) -> Result<T, SettingsError> {
    serde_path_to_error::deserialize(value).map_err(|e| SettingsError::Invalid {
        what,
        setting: e.path().to_string(),
        message: e.inner().to_string(),
    })
}

/// The dotted paths of every number in `s` (nested structs as `kick.gamma`).
pub fn number_names<T: Serialize>(s: &T) -> Vec<String> {
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
        if let serde_json::Value::Object(map) = v {
            for (k, x) in map {
                let name = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                match x {
                    serde_json::Value::Object(_) => walk(&name, x, out),
                    serde_json::Value::Number(_) | serde_json::Value::Null => out.push(name),
                    _ => {}
                }
            }
        }
    }
    let mut out = Vec::new();
    if let Ok(v) = serde_json::to_value(s) {
        walk("", &v, &mut out);
    }
    out
}

/// Sets the number at the dotted path `name` to `x` and checks the result
/// (every range, as [`validate`]); on error `s` is unchanged.
pub fn set<T: Serialize + DeserializeOwned>(what: &'static str, s: &mut T, name: &str, x: f64) -> Result<(), SettingsError> {
    let unknown = || SettingsError::Unknown { what, setting: crate::error::clip(name).to_string(), known: number_names(&*s).join(", ") };
    let mut value = serde_json::to_value(&*s).map_err(|e| SettingsError::Invalid { what, setting: name.into(), message: e.to_string() })?;
    let mut slot = &mut value;
    for key in name.split('.') {
        slot = slot.as_object_mut().and_then(|m| m.get_mut(key)).ok_or_else(unknown)?;
    }
    if !matches!(slot, serde_json::Value::Number(_) | serde_json::Value::Null) {
        return Err(SettingsError::NotANumber { what, setting: name.into() });
    }
    // A non-finite x becomes null, which the field's rule rejects.
    *slot = serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, serde_json::Value::Number);
    *s = from_value(what, value)?;
    Ok(())
}
