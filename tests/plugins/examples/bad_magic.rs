//! A header that does not start with the magic bytes.
hoist_test_plugins::test_plugin_entry!(
    |h| h.prefix.magic = *b"NOTHOIST",
    hoist_test_plugins::register
);
