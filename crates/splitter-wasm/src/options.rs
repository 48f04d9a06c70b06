//! `World`'s options object: the physics settings
//! ([`splitter_sim::Settings`]) from JS, checked the way `args` checks
//! arguments.
//!
//! `undefined` or `null` is every default. Anything else must be a plain
//! object whose keys are among [`NAMES`] (else a `TypeError` naming the
//! unknown key); each value is of its option's type or `undefined` (the
//! default), else a `TypeError` naming the option. A value of the right
//! type out of range is a `RangeError` naming the option by its JS name,
//! as the other engine errors are.

use crate::args;
use crate::error::{self, js_error};
use splitter_sim::{Release, Settings};
use wasm_bindgen::JsValue;

/// The JS option names and the `Settings` field each one sets, in the
/// order of the TypeScript interface.
pub(crate) const NAMES: [(&str, &str); 19] = [
    ("release", "release"),
    ("projectileMass", "projectile_mass"),
    ("pushRadius", "push_radius"),
    ("pushFraction", "push_fraction"),
    ("convexParts", "convex_parts"),
    ("shardContacts", "shard_contacts"),
    ("floorGuard", "floor_guard"),
    ("solverIterations", "solver_iterations"),
    ("stabilizationIterations", "stabilization_iterations"),
    ("pgsIterations", "pgs_iterations"),
    ("ccd", "ccd"),
    ("ccdSubsteps", "ccd_substeps"),
    ("softCcd", "soft_ccd"),
    ("contactSkin", "contact_skin"),
    ("contactClustering", "contact_clustering"),
    ("lengthUnit", "length_unit"),
    ("sleepSpeed", "sleep_speed"),
    ("timeUntilSleep", "time_until_sleep"),
    ("angularDamping", "angular_damping"),
];

/// The JS name of `Settings` field `field` (itself when unknown).
pub(crate) fn js_name(field: &str) -> &str {
    NAMES
        .iter()
        .find(|(_, rust)| *rust == field)
        .map_or(field, |(js, _)| js)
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
    let listed = NAMES.map(|(js, _)| js).join(", ");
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
            .is_some_and(|k| NAMES.iter().any(|(js, _)| *js == k));
        if !known {
            let shown = key.as_string().unwrap_or_else(|| "a symbol".into());
            return Err(js_sys::TypeError::new(&format!(
                "options: unknown option '{shown}' (known: {listed})"
            ))
            .into());
        }
    }
    let get = |name: &str| -> Result<Option<JsValue>, JsValue> {
        let value =
            js_sys::Reflect::get(options, &JsValue::from_str(name)).map_err(not_an_object)?;
        Ok((!value.is_undefined()).then_some(value))
    };
    let number = |name: &str| -> Result<Option<f64>, JsValue> {
        get(name)?
            .map(|v| args::number(name, &v))
            .transpose()?
            .map(|x| error::finite(name, x).map_err(js_error))
            .transpose()
    };
    let boolean = |name: &str| -> Result<Option<bool>, JsValue> {
        get(name)?
            .map(|v| {
                v.as_bool()
                    .ok_or_else(|| args::type_error(name, "a boolean", &v))
            })
            .transpose()
    };
    let count = |name: &str| -> Result<Option<usize>, JsValue> {
        number(name)?
            .map(|x| whole(name, x).map_err(js_error))
            .transpose()
    };
    // f32 settings: out-of-f32-range values become ±f32::MAX so that the
    // range check below names them rather than calling them infinite.
    let single = |name: &str| -> Result<Option<f32>, JsValue> {
        Ok(number(name)?.map(|x| x.clamp(-f64::from(f32::MAX), f64::from(f32::MAX)) as f32))
    };
    if let Some(v) = get("release")? {
        s.release = release(&v)?;
    }
    if let Some(v) = number("projectileMass")? {
        s.projectile_mass = v;
    }
    if let Some(v) = number("pushRadius")? {
        s.push_radius = v;
    }
    if let Some(v) = number("pushFraction")? {
        s.push_fraction = v;
    }
    if let Some(v) = boolean("convexParts")? {
        s.convex_parts = v;
    }
    if let Some(v) = boolean("shardContacts")? {
        s.shard_contacts = v;
    }
    if let Some(v) = boolean("floorGuard")? {
        s.floor_guard = v;
    }
    if let Some(v) = count("solverIterations")? {
        s.solver_iterations = v;
    }
    if let Some(v) = count("stabilizationIterations")? {
        s.stabilization_iterations = v;
    }
    if let Some(v) = count("pgsIterations")? {
        s.pgs_iterations = v;
    }
    if let Some(v) = boolean("ccd")? {
        s.ccd = v;
    }
    if let Some(v) = count("ccdSubsteps")? {
        s.ccd_substeps = v;
    }
    if let Some(v) = single("softCcd")? {
        s.soft_ccd = v;
    }
    if let Some(v) = single("contactSkin")? {
        s.contact_skin = v;
    }
    if let Some(v) = boolean("contactClustering")? {
        s.contact_clustering = v;
    }
    if let Some(v) = single("lengthUnit")? {
        s.length_unit = v;
    }
    if let Some(v) = single("sleepSpeed")? {
        s.sleep_speed = v;
    }
    if let Some(v) = single("timeUntilSleep")? {
        s.time_until_sleep = v;
    }
    if let Some(v) = single("angularDamping")? {
        s.angular_damping = v;
    }
    validate(&s).map_err(js_error)?;
    Ok(s)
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
    let set = |name: &str, value: JsValue| {
        // A fresh plain object: setting a property cannot fail.
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(name), &value);
    };
    let s = settings;
    set("release", JsValue::from_str(release_name(release)));
    set("projectileMass", s.projectile_mass.into());
    set("pushRadius", s.push_radius.into());
    set("pushFraction", s.push_fraction.into());
    set("convexParts", s.convex_parts.into());
    set("shardContacts", s.shard_contacts.into());
    set("floorGuard", s.floor_guard.into());
    set("solverIterations", (s.solver_iterations as f64).into());
    set(
        "stabilizationIterations",
        (s.stabilization_iterations as f64).into(),
    );
    set("pgsIterations", (s.pgs_iterations as f64).into());
    set("ccd", s.ccd.into());
    set("ccdSubsteps", (s.ccd_substeps as f64).into());
    set("softCcd", f64::from(s.soft_ccd).into());
    set("contactSkin", f64::from(s.contact_skin).into());
    set("contactClustering", s.contact_clustering.into());
    set("lengthUnit", f64::from(s.length_unit).into());
    set("sleepSpeed", f64::from(s.sleep_speed).into());
    set("timeUntilSleep", f64::from(s.time_until_sleep).into());
    set("angularDamping", f64::from(s.angular_damping).into());
    object.into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_settings_field_has_one_js_name() {
        let s = Settings::default();
        // Each name once, on both sides.
        for (i, (js, rust)) in NAMES.iter().enumerate() {
            assert!(NAMES[i + 1..].iter().all(|(j, r)| j != js && r != rust));
        }
        assert_eq!(js_name("projectile_mass"), "projectileMass");
        assert_eq!(js_name("time_until_sleep"), "timeUntilSleep");
        // The Debug print names every field: all are in the table.
        let debug = format!("{s:?}");
        let fields = debug.matches(": ").count();
        assert_eq!(fields, NAMES.len(), "{debug}");
        for (_, rust) in NAMES {
            assert!(debug.contains(&format!("{rust}: ")), "{rust} in {debug}");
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
