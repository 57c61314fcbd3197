//! A plugin that speaks a future ABI version.
hoist_test_plugins::test_plugin_entry!(|h| h.prefix.abi_version = 99, hoist_test_plugins::register);
