//! A plugin built against another hoist version.
hoist_test_plugins::test_plugin_entry!(
    |h| h.hoist_version = hoist_engine::plugin::RawStr::new("0.0.1"),
    hoist_test_plugins::register
);
