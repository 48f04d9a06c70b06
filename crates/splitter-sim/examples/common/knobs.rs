//! The examples' tuning knobs: [`Settings`] from the environment.
//! Each is optional; unset or unparsable, the default stays:
//! CCD=0|1, PARTS=0|1, CONTACTS=0|1, CLUSTER=0|1, GUARD=0|1, SOFT_CCD=m,
//! SKIN=m, FREQ=Hz, SFREQ=Hz, ITER=n, STAB=n, PGS=n, UNIT=m, SLEEP=m/s, SLEEP_T=s,
//! SUBSTEPS=n (CCD), PROJECTILE=kg, FRACTION=0–1, ANGDAMP=1/s.

use splitter_sim::Settings;

/// The environment variable `name` parsed as a `T`, if set and valid.
pub fn env<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::var(name).ok()?.parse().ok()
}

/// [`Settings::default`] with every knob that is set.
pub fn settings() -> Settings {
    let mut s = Settings::default();
    let flag = |name: &str, value: &mut bool| {
        if let Some(v) = env::<u8>(name) {
            *value = v != 0;
        }
    };
    flag("CCD", &mut s.ccd);
    flag("PARTS", &mut s.convex_parts);
    flag("CONTACTS", &mut s.shard_contacts);
    flag("CLUSTER", &mut s.contact_clustering);
    flag("GUARD", &mut s.floor_guard);
    s.soft_ccd = env("SOFT_CCD").unwrap_or(s.soft_ccd);
    s.contact_skin = env("SKIN").unwrap_or(s.contact_skin);
    s.solver_iterations = env("ITER").unwrap_or(s.solver_iterations);
    s.stabilization_iterations = env("STAB").unwrap_or(s.stabilization_iterations);
    s.pgs_iterations = env("PGS").unwrap_or(s.pgs_iterations);
    s.contact_frequency = env("FREQ").unwrap_or(s.contact_frequency);
    s.static_contact_frequency = env("SFREQ").unwrap_or(s.static_contact_frequency);
    s.length_unit = env("UNIT").unwrap_or(s.length_unit);
    s.sleep_speed = env("SLEEP").unwrap_or(s.sleep_speed);
    s.time_until_sleep = env("SLEEP_T").unwrap_or(s.time_until_sleep);
    s.ccd_substeps = env("SUBSTEPS").unwrap_or(s.ccd_substeps);
    s.projectile_mass = env("PROJECTILE").unwrap_or(s.projectile_mass);
    s.push_fraction = env("FRACTION").unwrap_or(s.push_fraction);
    s.angular_damping = env("ANGDAMP").unwrap_or(s.angular_damping);
    s
}
