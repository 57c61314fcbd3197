//! A plugin built with the other profile (release for a debug host and the other way round).
hoist_test_plugins::test_plugin_entry!(
    |h| h.build_flags ^= hoist_engine::plugin::header::build_flags::DEBUG_ASSERTIONS,
    hoist_test_plugins::register
);
