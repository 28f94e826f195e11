//! The names users type for the library's choices (formulation, solver,
//! terrain, behavior, ...): one table per enum, next to the enum, from which
//! [`crate::named_enum!`] derives `name()`, `ALL`, `NAMES`, `Display`, `FromStr` and
//! serde (the value is its name). The CLI parses its options with them
//! (`Named::NAMES` are its possible values), the wasm options and status use
//! the same names, and an unknown name is an [`InputError::UnknownChoice`]
//! listing the known ones.

use crate::error::InputError;

/// An enum whose values have user-facing names.
pub trait Named: Copy + Sized + 'static {
    /// What the value is, for error messages ("formulation", "terrain").
    const KIND: &'static str;
    /// Every value, in declaration order.
    const ALL: &'static [Self];
    /// Their names, in the same order.
    const NAMES: &'static [&'static str];

    fn name(self) -> &'static str;

    /// The value named `name`, or an error listing the names.
    fn from_name(name: &str) -> Result<Self, InputError> {
        Self::NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| Self::ALL[i])
            .ok_or_else(|| InputError::UnknownChoice { kind: Self::KIND, name: crate::error::clip(name).to_string(), expected: Self::NAMES })
    }
}

/// `named_enum!(Formulation, "formulation" { Conic => "conic", Qp => "qp" });`
/// implements [`Named`], `Display`, `FromStr` and serde (as the name) for a
/// fieldless enum, and an inherent `name()` so that callers need no import.
#[macro_export]
macro_rules! named_enum {
    ($ty:ident, $kind:literal { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $crate::names::Named for $ty {
            const KIND: &'static str = $kind;
            const ALL: &'static [Self] = &[$($ty::$variant),+];
            const NAMES: &'static [&'static str] = &[$($name),+];
            fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }
        }

        impl $ty {
            /// The user-facing name (see [`crate::names`]).
            pub fn name(self) -> &'static str {
                <$ty as $crate::names::Named>::name(self)
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::error::InputError;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <$ty as $crate::names::Named>::from_name(s)
            }
        }

        impl ::serde::Serialize for $ty {
            fn serialize<S: ::serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }

        impl<'de> ::serde::Deserialize<'de> for $ty {
            fn deserialize<D: ::serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <::std::borrow::Cow<'de, str> as ::serde::Deserialize>::deserialize(d)?;
                <$ty as $crate::names::Named>::from_name(&s).map_err(::serde::de::Error::custom)
            }
        }
    };
}
