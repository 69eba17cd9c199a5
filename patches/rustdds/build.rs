//! rustdds 0.15.1 from the cargo registry with `fixes/*.patch` applied (see ../README.md).

include!("../patched_crate.rs");

fn main() {
    build(Release {
        name: "rustdds",
        version: "0.15.1",
    });
}
