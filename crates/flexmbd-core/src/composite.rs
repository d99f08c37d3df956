//! The composite items of a model description, catenaries and pantographs, expanded into ordinary
//! items before the model is built: what they expand into is addressed by name like any other.

use crate::catenary::{self, CatenaryDesign};
use crate::error::Result;
use crate::model::ModelSpec;
use crate::pantograph;

/// `spec` with its catenaries and pantographs expanded: the catenaries' items first in their
/// collections, then the model's own, then the pantographs'; each catenary shape-found where `find`
/// (else as [`catenary::expand`] gives it), with what its shape finding found. None without
/// composites.
pub fn expanded(spec: &ModelSpec, find: bool) -> Result<Option<(ModelSpec, Vec<CatenaryDesign>)>> {
    if spec.catenaries.is_empty() && spec.pantographs.is_empty() {
        return Ok(None);
    }
    let gravity = match spec.gravity.planar() {
        Some(g) if spec.dimension == 2 => g,
        _ => {
            return Err(crate::Error::model(
                "model",
                "dimension",
                "catenaries and pantographs are planar: they need a planar model (dimension = 2)",
            ))
        }
    };
    let mut model = ModelSpec {
        gravity: spec.gravity,
        ..ModelSpec::default()
    };
    let mut designs = Vec::new();
    let mut parts = Vec::new();
    for c in &spec.catenaries {
        parts.push(if find {
            let (items, design) = catenary::design(c, gravity)?;
            designs.push(design);
            items
        } else {
            catenary::expand(c)?
        });
    }
    parts.push(ModelSpec {
        catenaries: Vec::new(),
        pantographs: Vec::new(),
        ..spec.clone()
    });
    for part in parts {
        append(&mut model, part);
    }
    for p in &spec.pantographs {
        let items = pantograph::expand(p, &model.beams, gravity)?;
        append(&mut model, items);
    }
    Ok(Some((model, designs)))
}

/// Appends `part`'s items to `model`'s collections.
fn append(model: &mut ModelSpec, part: ModelSpec) {
    model.beams.extend(part.beams);
    model.rigid_bodies.extend(part.rigid_bodies);
    model.joints.extend(part.joints);
    model.loads.extend(part.loads);
    model.springs.extend(part.springs);
    model.contacts.extend(part.contacts);
    model.point_contacts.extend(part.point_contacts);
    model.sensors.extend(part.sensors);
}
