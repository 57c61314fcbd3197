//! The registration table of the crane skills: what the CLI links in by default and what
//! `libhoist_skills.so` exports as a plugin (`hoist --no-builtin-skills --plugin ...`). Both
//! paths call [`register`], so they register the same node types with the same models.

use hoist_engine::{DuplicateNode, Registry};

/// How a skill's file registers its node type(s).
type RegisterSkill = fn(&mut Registry) -> Result<(), DuplicateNode>;

/// One registration function per skill (each skill's file exports its own). Adding a skill
/// is one line here.
const SKILLS: &[RegisterSkill] = &[crate::basic::register];

/// Register every crane skill.
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    for skill in SKILLS {
        skill(registry)?;
    }
    Ok(())
}
