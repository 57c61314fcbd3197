//! A plugin whose registration function panics.
fn register(_registry: &mut hoist_engine::Registry) {
    panic!("registration exploded")
}
hoist_engine::export_plugin!(register);
