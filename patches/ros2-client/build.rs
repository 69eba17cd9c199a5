//! ros2-client 0.12.1 from the cargo registry with `fixes/*.patch` applied (see
//! ../README.md).

include!("../patched_crate.rs");

fn main() {
    build(Release {
        name: "ros2-client",
        version: "0.12.1",
    });
}
