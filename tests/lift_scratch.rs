//! scratch
use crate::lift_support::*;

#[test]
fn scratch_acrylic() {
    let s = load_scenario("acrylic.yaml", &[]);
    let mut l = lift("lift_plate.xml", s);
    let o = l.run(300.0);
    println!("{}", describe(&o));
    for e in &o.events { println!("{e:?}"); }
}
