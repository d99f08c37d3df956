//! Checks of model values, each returning the value or an error that names the item and the
//! parameter, the value found and what is allowed.

use crate::error::{Error, Result};
use crate::math::{Vec2, Vec3};
use crate::model::{Fibre, Rotation, SectionSpec, Vector};
use crate::time_function::TimeFunction;
use std::collections::HashSet;

/// `v` if it is finite.
pub(crate) fn finite(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number"),
        ))
    }
}

/// The point (y, z) [m] of `fibre` in the section of beam `beam`, checked to lie within it: a
/// planar beam's fibre on its first axis (z = 0) between its bottom and top fibres, a spatial
/// beam's y and z each within the section's extent (round sections: its radius); None for the
/// largest stress around the section.
pub(crate) fn fibre(
    (item, parameter): (&str, &str),
    (beam, section): (&str, &SectionSpec),
    spatial: bool,
    fibre: Fibre,
) -> Result<Option<[f64; 2]>> {
    let Some([y, z]) = section.fibre_point(fibre) else {
        return Ok(None);
    };
    let (y, z) = (finite(item, parameter, y)?, finite(item, parameter, z)?);
    if !spatial && (z != 0.0 || matches!(fibre, Fibre::Around { .. })) {
        return Err(Error::model(
            item,
            parameter,
            format!("beam '{beam}' is planar: its fibres are y [m] along the left normal, \"top\", \"bottom\" or \"largest\" ([y, z] and angles are a spatial beam's)"),
        ));
    }
    let slack = 1e-12 * section.surface();
    let within = |v: f64| v <= section.fibre_top + slack && v >= section.fibre_bottom - slack;
    if within(y) && within(z) {
        return Ok(Some([y, z]));
    }
    let (shown, allowed) = if spatial {
        (format!("({y}, {z})"), "y and z each")
    } else {
        (y.to_string(), "y")
    };
    Err(Error::model(
        item,
        parameter,
        format!(
            "{shown} m lies outside the section of beam '{beam}'; allowed are {allowed} from {} m (bottom) to {} m (top)",
            section.fibre_bottom, section.fibre_top
        ),
    ))
}

/// `v` if it is finite and > 0.
pub(crate) fn positive(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number > 0"),
        ))
    }
}

/// `v` if it is finite and ≥ 0.
pub(crate) fn non_negative(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number ≥ 0"),
        ))
    }
}

/// The characters a name may not hold: `/` (a group path in a results file), `,` (a list on the
/// command line) and `:` (the names the core gives, `beam:corner1`), and control characters.
const RESERVED_IN_NAMES: [char; 3] = ['/', ',', ':'];

/// The `kind` ("beams", "joints", …) named `names` must have distinct names that are not empty
/// or blank, not `.` or `..`, and hold none of [`RESERVED_IN_NAMES`] nor control characters.
pub(super) fn names<'a>(kind: &str, names: impl Iterator<Item = &'a str>) -> Result<()> {
    let mut seen = HashSet::new();
    for n in names {
        let reserved = n.chars().any(|c| RESERVED_IN_NAMES.contains(&c) || c.is_control());
        if reserved || n.trim().is_empty() || n == "." || n == ".." {
            return Err(Error::model(
                if n.trim().is_empty() { kind } else { n },
                "name",
                format!(
                    "the name {n:?} is not allowed; a name is text without / , : or control characters, not blank, '.' or '..'"
                ),
            ));
        }
        if !seen.insert(n) {
            return Err(Error::model(
                n,
                "name",
                format!("two {kind} are named '{n}'; names must be unique"),
            ));
        }
    }
    Ok(())
}

/// The planar vector `v` (finite components), refused with three components.
pub(crate) fn planar_vector(item: &str, parameter: &str, v: &Vector) -> Result<Vec2> {
    let Some([x, y]) = v.planar() else {
        return Err(Error::model(
            item,
            parameter,
            format!(
                "{:?} has three components; a planar model (dimension = 2) takes [x, y]",
                v.components()
            ),
        ));
    };
    Ok(Vec2::new(
        finite(item, &format!("{parameter}[0]"), x)?,
        finite(item, &format!("{parameter}[1]"), y)?,
    ))
}

/// The spatial vector `v` (finite components; [x, y] is [x, y, 0]).
pub(crate) fn spatial_vector(item: &str, parameter: &str, v: &Vector) -> Result<Vec3> {
    let [x, y, z] = v.spatial();
    Ok(Vec3::new(
        finite(item, &format!("{parameter}[0]"), x)?,
        finite(item, &format!("{parameter}[1]"), y)?,
        finite(item, &format!("{parameter}[2]"), z)?,
    ))
}

/// The planar angle θ [rad] of `r`, refused as a rotation vector.
pub(crate) fn planar_angle(item: &str, parameter: &str, r: &Rotation) -> Result<f64> {
    let Some(theta) = r.planar() else {
        return Err(Error::model(
            item,
            parameter,
            format!(
                "{:?} is a rotation vector; a planar model (dimension = 2) takes an angle θ about z",
                r.spatial()
            ),
        ));
    };
    finite(item, parameter, theta)
}

/// The rotation vector φ [rad] of `r` (finite components; θ is (0, 0, θ)).
pub(crate) fn rotation_vector(item: &str, parameter: &str, r: &Rotation) -> Result<Vec3> {
    spatial_vector(item, parameter, &Vector::Spatial(r.spatial()))
}

/// The drive angle f(t) [rad] of `item`'s revolute joint (its `angle`): a valid function with
/// f(0) = 0, the angle turned since the start.
pub(crate) fn turned_angle(item: &str, f: &TimeFunction) -> Result<TimeFunction> {
    f.validate().map_err(|m| Error::model(item, "angle", m))?;
    let f0 = f.value(0.0);
    if f0.abs() > 1e-12 {
        return Err(Error::model(
            item,
            "angle",
            format!(
                "the drive's angle at t = 0 is {f0} rad; it is the angle turned since the start, so it must start at 0"
            ),
        ));
    }
    Ok(f.clone())
}

/// The index of the item of `kind` (singular, plural: "beam", "beams") named `name` among `names`,
/// or the error of `item`'s `parameter` that lists the names there are.
pub(crate) fn named<'a>(
    (kind, kinds): (&str, &str),
    mut names: impl Iterator<Item = &'a str> + Clone,
    item: &str,
    parameter: &str,
    name: &str,
) -> Result<usize> {
    names.clone().position(|n| n == name).ok_or_else(|| {
        let known: Vec<&str> = names.by_ref().collect();
        Error::model(
            item,
            parameter,
            format!("no {kind} named '{name}'; {kinds} are {known:?}"),
        )
    })
}

/// A sliding joint's friction of `item`: μ ≥ 0 and v_ε > 0.
pub fn friction(item: &str, f: &crate::model::Friction) -> Result<()> {
    non_negative(item, "friction.coefficient", f.coefficient)?;
    positive(item, "friction.regularization_velocity", f.regularization_velocity)?;
    Ok(())
}
