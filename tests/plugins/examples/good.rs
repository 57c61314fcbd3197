//! A valid plugin: this build's header, the nodes of `hoist_test_plugins::register`.
hoist_engine::export_plugin!(hoist_test_plugins::register);
