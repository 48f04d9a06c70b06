//! `World`'s options object: the physics settings
//! ([`splitter_sim::Settings`]) from JS, checked the way `args` checks
//! arguments.
//!
//! `undefined` or `null` is every default. Anything else must be a plain
//! object whose keys are among [`OPTIONS`] (else a `TypeError` naming the
//! unknown key); each value is of its option's type or `undefined` (the
//! default), else a `TypeError` naming the option. A value of the right
//! type out of range is a `RangeError` naming the option by its JS name,
//! as the other engine errors are.

use crate::args;
use crate::error::{self, js_error};
use splitter_sim::{Release, Settings};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsValue;

/// The TypeScript type of `World`'s options object (its keys are [`OPTIONS`], in order; a test checks it).
// Read by the custom section below (which rustc does not count as a use)
// and by the tests.
#[allow(dead_code)]
const WORLD_OPTIONS_TS: &str = r#"
/** When the loose pieces a strike frees leave the pane. */
export type Release = "onStrike" | "onKnockOut";

/** The physics settings of a `World`; every one is optional. */
export interface WorldOptions {
  /** When freed pieces fall: right after the strike (`World.struck`), or
   * only when knocked out. Default "onStrike". */
  release?: Release;
  /** Mass of the projectile, kg, 0–1000. Default 0.1. */
  projectileMass?: number;
  /** Distance at which the push on a freed piece falls to 1/e, m. Default 0.1. */
  pushRadius?: number;
  /** Fraction of the projectile's momentum handed to the freed pieces, 0–1. Default 0.5. */
  pushFraction?: number;
  /** A loose shard collides as its convex parts (else its hull). Default false. */
  convexParts?: boolean;
  /** Shards collide with each other. Default false. */
  shardContacts?: boolean;
  /** Corners that went through the floor are moved back after each step. Default true. */
  floorGuard?: boolean;
  /** Rapier's solver iterations a step, 1–64. Default 4. */
  solverIterations?: number;
  /** Rapier's stabilization iterations, 0–64. Default 1. */
  stabilizationIterations?: number;
  /** Rapier's velocity (PGS) iterations within each solver iteration, 1–64. Default 1. */
  pgsIterations?: number;
  /** Full CCD for the fast shards: each step, a shard faster than 0.2 m/s is swept against the slower ones. Default false. */
  ccd?: boolean;
  /** Rapier's largest number of CCD substeps, 0–16. Default 1. */
  ccdSubsteps?: number;
  /** Soft-CCD prediction distance, m, 0–10. Default 0. */
  softCcd?: number;
  /** Contact skin, m, 0–0.01. Default 0. */
  contactSkin?: number;
  /** Contacts between two colliders that share (nearly) one normal are merged into one of at most 4 points (rapier's contact clustering). Default true. */
  contactClustering?: boolean;
  /** Stiffness of shard-on-shard contacts (rapier's contact_softness natural frequency), Hz, 1–10000. Default 30. */
  contactFrequency?: number;
  /** Stiffness of contacts with the room and the held glass (rapier's static_contact_softness), Hz, 1–10000. Default 60. */
  staticContactFrequency?: number;
  /** Rapier's length unit, m. Default 0.5. */
  lengthUnit?: number;
  /** Speed under which a body may fall asleep, m/s, 0–10. Default 0.025. */
  sleepSpeed?: number;
  /** Time under that speed before a body sleeps, s, 0–60. Default 0.5. */
  timeUntilSleep?: number;
  /** Angular damping of a falling shard, 1/s. Default 1. */
  angularDamping?: number;
}
"#;

#[wasm_bindgen(typescript_custom_section)]
const _: &str = WORLD_OPTIONS_TS;

/// How one option's JS value is read and written, with the `Settings`
/// field it sets (a plain function, so the table below can be a `const`).
#[derive(Clone, Copy)]
pub(crate) enum Field {
    /// `"onStrike"` or `"onKnockOut"`.
    Release(fn(&mut Settings) -> &mut Release),
    /// A finite number.
    Number(fn(&mut Settings) -> &mut f64),
    /// A finite number stored as `f32`.
    Single(fn(&mut Settings) -> &mut f32),
    /// A non-negative integer (iterations, substeps).
    Count(fn(&mut Settings) -> &mut usize),
    /// A boolean.
    Flag(fn(&mut Settings) -> &mut bool),
}

/// One option of `WorldOptions`: its JS name, the `Settings` field it
/// sets, and how.
#[derive(Clone, Copy)]
pub(crate) struct Opt {
    pub js: &'static str,
    pub rust: &'static str,
    pub field: Field,
}

/// Lists each option once, as `"jsName" => settings_field: Kind`.
macro_rules! options {
    ($($js:literal => $field:ident : $kind:ident),* $(,)?) => {
        /// Every option, in the order of the TypeScript interface: the one
        /// list that parsing, [`to_js`] and the tests read.
        pub(crate) const OPTIONS: &[Opt] = &[$(Opt {
            js: $js,
            rust: stringify!($field),
            field: Field::$kind(|s| &mut s.$field),
        }),*];
    };
}

options! {
    "release" => release: Release,
    "projectileMass" => projectile_mass: Number,
    "pushRadius" => push_radius: Number,
    "pushFraction" => push_fraction: Number,
    "convexParts" => convex_parts: Flag,
    "shardContacts" => shard_contacts: Flag,
    "floorGuard" => floor_guard: Flag,
    "solverIterations" => solver_iterations: Count,
    "stabilizationIterations" => stabilization_iterations: Count,
    "pgsIterations" => pgs_iterations: Count,
    "ccd" => ccd: Flag,
    "ccdSubsteps" => ccd_substeps: Count,
    "softCcd" => soft_ccd: Single,
    "contactSkin" => contact_skin: Single,
    "contactClustering" => contact_clustering: Flag,
    "contactFrequency" => contact_frequency: Single,
    "staticContactFrequency" => static_contact_frequency: Single,
    "lengthUnit" => length_unit: Single,
    "sleepSpeed" => sleep_speed: Single,
    "timeUntilSleep" => time_until_sleep: Single,
    "angularDamping" => angular_damping: Single,
}

/// The JS name of `Settings` field `field` (itself when unknown).
pub(crate) fn js_name(field: &str) -> &str {
    OPTIONS
        .iter()
        .find(|o| o.rust == field)
        .map_or(field, |o| o.js)
}

/// The JS name of a release mode.
pub(crate) fn release_name(release: Release) -> &'static str {
    match release {
        Release::OnStrike => "onStrike",
        Release::OnKnockOut => "onKnockOut",
    }
}

/// A release mode from its JS name (`"onStrike"`, `"onKnockOut"`).
pub(crate) fn parse_release(name: &str) -> Result<Release, String> {
    match name {
        "onStrike" => Ok(Release::OnStrike),
        "onKnockOut" => Ok(Release::OnKnockOut),
        _ => Err(format!(
            "release must be 'onStrike' or 'onKnockOut', got '{}'",
            name.chars().take(40).collect::<String>()
        )),
    }
}

/// A release mode from a JS value: a string (else a `TypeError`) that
/// names a mode (else a `RangeError`).
pub(crate) fn release(value: &JsValue) -> Result<Release, JsValue> {
    let Some(name) = args::optional_string("release", value)? else {
        return Err(args::type_error("release", "a string", value));
    };
    parse_release(&name).map_err(js_error)
}

/// The settings an options object asks for (see the module's doc).
pub(crate) fn settings(options: &JsValue) -> Result<Settings, JsValue> {
    let mut s = Settings::default();
    if options.is_undefined() || options.is_null() {
        return Ok(s);
    }
    let listed = OPTIONS.iter().map(|o| o.js).collect::<Vec<_>>().join(", ");
    if !options.is_object() || js_sys::Array::is_array(options) {
        return Err(args::type_error(
            "options",
            &format!("an object {{ {listed} }}"),
            options,
        ));
    }
    let not_an_object = |_| args::type_error("options", "a plain object", options);
    for key in js_sys::Reflect::own_keys(options)
        .map_err(not_an_object)?
        .iter()
    {
        let known = key
            .as_string()
            .is_some_and(|k| OPTIONS.iter().any(|o| o.js == k));
        if !known {
            let shown = key.as_string().unwrap_or_else(|| "a symbol".into());
            return Err(js_sys::TypeError::new(&format!(
                "options: unknown option '{shown}' (known: {listed})"
            ))
            .into());
        }
    }
    for option in OPTIONS {
        let name = option.js;
        let value =
            js_sys::Reflect::get(options, &JsValue::from_str(name)).map_err(not_an_object)?;
        if !value.is_undefined() {
            read(option.field, name, &value, &mut s)?;
        }
    }
    validate(&s).map_err(js_error)?;
    Ok(s)
}

/// Sets `field` of `settings` from the JS `value` of option `name`: a
/// `TypeError` for a value of the wrong type, a `RangeError` for a
/// non-finite number or a count that is not a non-negative integer (the
/// ranges themselves are checked by `Settings::validate`).
fn read(field: Field, name: &str, value: &JsValue, settings: &mut Settings) -> Result<(), JsValue> {
    let number = || -> Result<f64, JsValue> {
        let x = args::number(name, value)?;
        error::finite(name, x).map_err(js_error)
    };
    match field {
        Field::Release(slot) => *slot(settings) = release(value)?,
        Field::Number(slot) => *slot(settings) = number()?,
        // Out-of-f32-range values become ±f32::MAX, so that the range
        // check names them rather than calling them infinite.
        Field::Single(slot) => {
            *slot(settings) = number()?.clamp(-f64::from(f32::MAX), f64::from(f32::MAX)) as f32
        }
        Field::Count(slot) => *slot(settings) = whole(name, number()?).map_err(js_error)?,
        Field::Flag(slot) => {
            *slot(settings) = value
                .as_bool()
                .ok_or_else(|| args::type_error(name, "a boolean", value))?
        }
    }
    Ok(())
}

/// `Settings::validate`, its message naming the option by its JS name.
pub(crate) fn validate(settings: &Settings) -> Result<(), String> {
    settings.validate().map_err(|e| match e {
        splitter::Error::NotFinite { what, value } => {
            format!("{} must be a finite number, got {value}", js_name(what))
        }
        splitter::Error::OutOfRange {
            what,
            value,
            allowed,
        } => format!("{} = {value} is out of range: {allowed}", js_name(what)),
        other => other.to_string(),
    })
}

/// A whole number of iterations or substeps: a non-negative integer
/// (the range itself is checked by `Settings::validate`). Values past
/// 2^32 saturate, which that range check then refuses.
pub(crate) fn whole(what: &str, value: f64) -> Result<usize, String> {
    if value < 0.0 || value.fract() != 0.0 {
        return Err(format!(
            "{what} must be a non-negative integer, got {value}"
        ));
    }
    Ok(value.min(f64::from(u32::MAX)) as usize)
}

/// The settings as a plain JS object with the option names (what
/// `World.options` returns).
pub(crate) fn to_js(settings: &Settings, release: Release) -> JsValue {
    let object = js_sys::Object::new();
    let mut s = Settings {
        release,
        ..*settings
    };
    for option in OPTIONS {
        let value = match option.field {
            Field::Release(slot) => JsValue::from_str(release_name(*slot(&mut s))),
            Field::Number(slot) => (*slot(&mut s)).into(),
            Field::Single(slot) => f64::from(*slot(&mut s)).into(),
            Field::Count(slot) => (*slot(&mut s) as f64).into(),
            Field::Flag(slot) => (*slot(&mut s)).into(),
        };
        // A fresh plain object: setting a property cannot fail.
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(option.js), &value);
    }
    object.into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_settings_field_has_one_js_name() {
        for (i, o) in OPTIONS.iter().enumerate() {
            assert!(OPTIONS[i + 1..]
                .iter()
                .all(|p| p.js != o.js && p.rust != o.rust));
        }
        assert_eq!(js_name("projectile_mass"), "projectileMass");
        assert_eq!(js_name("time_until_sleep"), "timeUntilSleep");
        // The Debug print names every field: all are in the table.
        let debug = format!("{:?}", Settings::default());
        assert_eq!(debug.matches(": ").count(), OPTIONS.len(), "{debug}");
        for o in OPTIONS {
            assert!(
                debug.contains(&format!("{}: ", o.rust)),
                "{} in {debug}",
                o.rust
            );
        }
    }

    /// The `name?:` keys of the TypeScript interface.
    fn typescript_keys() -> Vec<&'static str> {
        let body = WORLD_OPTIONS_TS
            .split("export interface WorldOptions {")
            .nth(1)
            .expect("the interface");
        body.lines()
            .filter_map(|line| line.trim().split_once("?:").map(|(key, _)| key))
            .collect()
    }

    #[test]
    fn the_typescript_interface_and_the_docs_list_every_option() {
        let table: Vec<&str> = OPTIONS.iter().map(|o| o.js).collect();
        assert_eq!(typescript_keys(), table);
        let docs = include_str!("../../../docs/wasm-api.md");
        for js in table {
            assert!(
                docs.contains(&format!("`{js}`")),
                "docs/wasm-api.md names `{js}`"
            );
        }
    }

    #[test]
    fn each_option_sets_its_own_field() {
        for o in OPTIONS {
            let mut s = Settings::default();
            match o.field {
                Field::Release(slot) => {
                    *slot(&mut s) = match *slot(&mut s) {
                        Release::OnStrike => Release::OnKnockOut,
                        Release::OnKnockOut => Release::OnStrike,
                    }
                }
                Field::Number(slot) => *slot(&mut s) += 1.0,
                Field::Single(slot) => *slot(&mut s) += 1.0,
                Field::Count(slot) => *slot(&mut s) += 1,
                Field::Flag(slot) => *slot(&mut s) ^= true,
            }
            let before = format!("{:?}", Settings::default());
            let after = format!("{s:?}");
            let changed: Vec<&str> = before
                .split(", ")
                .zip(after.split(", "))
                .filter(|(a, b)| a != b)
                .map(|(a, _)| a)
                .collect();
            assert_eq!(changed.len(), 1, "{}: {changed:?}", o.js);
            assert!(
                changed[0].contains(&format!("{}: ", o.rust)),
                "{}: {changed:?}",
                o.js
            );
        }
    }

    #[test]
    fn release_modes_by_name() {
        for mode in [Release::OnStrike, Release::OnKnockOut] {
            assert_eq!(parse_release(release_name(mode)), Ok(mode));
        }
        assert!(parse_release("on-strike")
            .unwrap_err()
            .contains("'onStrike'"));
    }

    #[test]
    fn errors_name_the_js_option() {
        let s = Settings {
            projectile_mass: -1.0,
            ..Settings::default()
        };
        let e = validate(&s).unwrap_err();
        assert!(e.starts_with("projectileMass = -1 is out of range"), "{e}");
        let s = Settings {
            sleep_speed: f32::NAN,
            ..Settings::default()
        };
        assert!(validate(&s)
            .unwrap_err()
            .starts_with("sleepSpeed must be a finite"));
        assert_eq!(validate(&Settings::default()), Ok(()));
    }

    #[test]
    fn whole_numbers() {
        assert_eq!(whole("ccdSubsteps", 4.0), Ok(4));
        assert_eq!(whole("ccdSubsteps", 0.0), Ok(0));
        assert_eq!(whole("ccdSubsteps", 1e300), Ok(u32::MAX as usize));
        for bad in [-1.0, 2.5, -0.5] {
            assert!(whole("ccdSubsteps", bad)
                .unwrap_err()
                .contains("ccdSubsteps"));
        }
    }
}
