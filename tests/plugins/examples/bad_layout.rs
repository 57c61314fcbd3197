//! A plugin whose shared types are laid out differently (say, another serde_json).
hoist_test_plugins::test_plugin_entry!(|h| h.layout_fingerprint ^= 1, hoist_test_plugins::register);
