//! Any bytes as an RTDE stream, as a client (or a controller) may send them: split into
//! packages as the fake and the client do, decode each as a client and as a server message,
//! and check that what decodes encodes back to the same package. Must never panic.
#![no_main]

use std::io::Cursor;

use hoist_ur3e::rtde::client::PackageReader;
use hoist_ur3e::rtde::{ClientMessage, Recipe, ServerMessage, output_type};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut stream = Cursor::new(data);
    let mut reader = PackageReader::default();
    while let Ok(Some((kind, payload))) = reader.next(&mut stream) {
        if let Ok(m) = ClientMessage::decode(kind, &payload) {
            let again = m.encode();
            let back = ClientMessage::decode(again[2], &again[3..]).expect("re-decodes");
            assert_eq!(back.encode(), again);
            if let ClientMessage::SetupOutputs { names, .. } = &m {
                let types: Option<Vec<_>> = names.iter().map(|n| output_type(n)).collect();
                if let Some(types) = types {
                    let recipe = Recipe { id: 1, names: names.clone(), types };
                    let _ = recipe.decode(&payload);
                }
            }
        }
        if let Ok(m) = ServerMessage::decode(kind, &payload) {
            let again = m.encode();
            let back = ServerMessage::decode(again[2], &again[3..]).expect("re-decodes");
            assert_eq!(back.encode(), again);
        }
    }
});
