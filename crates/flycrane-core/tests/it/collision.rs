//! The collision world on small hand-made scenes: each kind of contact is found where it must
//! be and nowhere else.

use flycrane_core::collision::Contact;
use flycrane_core::model::{Configuration, CraneState};
use flycrane_core::scene::{Scene, load::DiskAssets, load_str};
use flycrane_core::validity::Validator;

const BASE: &str = r#"
name = "collision test"
[flycrane]
platform_side = 1.4
cable_length = 2.0
tension_min = 0.5
tension_max = 10.0
load_mass = 1.2
robot_mass = 1.145
max_thrust = 20.06
wrench_semi_axes = [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]
robot_radius = 0.25
cable_radius = 0.01
[bounds]
position_min = [-10.0, -10.0, 0.0]
position_max = [10.0, 10.0, 10.0]
[start]
position = [0.0, 0.0, 1.0]
tilt_torsion_deg = [0.0, 0.0, 0.0]
alpha_deg = [60.0, 60.0, 60.0]
[goal]
position = [0.0, 0.0, 1.0]
tilt_torsion_deg = [0.0, 0.0, 0.0]
alpha_deg = [60.0, 60.0, 60.0]
"#;

fn scene(extra: &str) -> Scene {
    let text = format!("{BASE}\n{extra}");
    let assets = DiskAssets {
        dir: std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes"),
    };
    load_str(&text, "test.toml", None, &assets).expect("test scene loads")
}

fn contacts(scene: &Scene, q: &Configuration) -> Vec<Contact> {
    let v = Validator::new(scene);
    let state = CraneState::new(&scene.crane, q);
    let all = v.world.contacts(&state);
    assert_eq!(v.world.is_free(&state), all.is_empty());
    all
}

fn level(x: f64, y: f64, z: f64, alpha: f64) -> Configuration {
    Configuration::from_degrees([x, y, z], [0.0, 0.0, 0.0], [alpha; 3])
}

#[test]
fn open_space_has_no_contacts() {
    let s = scene("");
    assert!(contacts(&s, &level(0.0, 0.0, 1.0, 60.0)).is_empty());
}

#[test]
fn a_box_around_one_robot_touches_that_robot_only() {
    let s = scene("");
    let q = level(0.0, 0.0, 1.0, 60.0);
    let robot = CraneState::new(&s.crane, &q).robots[1];
    let s = scene(&format!(
        "[[obstacles]]\nshape = \"sphere\"\nradius = 0.1\ntranslation = [{}, {}, {}]\n",
        robot.x,
        robot.y,
        robot.z + 0.3
    ));
    assert_eq!(
        contacts(&s, &q),
        vec![Contact::RobotObstacle {
            robot: 2,
            obstacle: 1
        }]
    );
}

#[test]
fn a_thin_bar_across_a_cable_touches_that_cable() {
    let s = scene("");
    let q = level(0.0, 0.0, 1.0, 60.0);
    let st = CraneState::new(&s.crane, &q);
    let mid = (st.attachments[3] + st.robots[2]) * 0.5;
    // A vertical capsule through the middle of cable 4 (robot 3 holds cables 4 and 5).
    let s = scene(&format!(
        "[[obstacles]]\nshape = \"capsule\"\nradius = 0.02\nhalf_height = 0.3\ntranslation = [{}, {}, {}]\n",
        mid.x, mid.y, mid.z
    ));
    assert_eq!(
        contacts(&s, &q),
        vec![Contact::CableObstacle {
            cable: 4,
            obstacle: 1
        }]
    );
}

#[test]
fn the_platform_and_load_meet_obstacles_below() {
    let s = scene(
        "[load]\nshape = \"box\"\nhalf_extents = [1.0, 0.3, 0.05]\ntranslation = [0.0, 0.0, -0.5]\n\
         [[obstacles]]\nshape = \"box\"\nhalf_extents = [3.0, 3.0, 0.5]\n",
    );
    // Load bottom at z − 0.55, platform at z: above the slab (top at 0.5) at z = 1.2.
    assert!(contacts(&s, &level(0.0, 0.0, 1.2, 60.0)).is_empty());
    assert_eq!(
        contacts(&s, &level(0.0, 0.0, 0.9, 60.0)),
        vec![Contact::LoadObstacle { obstacle: 1 }]
    );
    // Sunk into the slab, the platform, the load and the cables' lower ends all meet it.
    let sunk = contacts(&s, &level(0.0, 0.0, 0.45, 60.0));
    assert!(
        sunk.contains(&Contact::PlatformObstacle { obstacle: 1 }),
        "{sunk:?}"
    );
    assert!(sunk.contains(&Contact::LoadObstacle { obstacle: 1 }));
    assert_eq!(
        sunk.iter()
            .filter(|c| matches!(c, Contact::CableObstacle { .. }))
            .count(),
        6
    );
}

#[test]
fn robots_leaning_over_the_platform_meet_each_other() {
    let s = scene("");
    // At α ≈ 102.5° each robot is right above the platform's centre (side midpoints are
    // 0.40 m from it, the robots' circles have radius 1.87 m).
    let inward = contacts(&s, &level(0.0, 0.0, 1.0, 102.0));
    assert!(
        inward.contains(&Contact::Robots { a: 1, b: 2 }),
        "{inward:?}"
    );
    assert!(contacts(&s, &level(0.0, 0.0, 1.0, 90.0)).is_empty());
}

#[test]
fn a_load_that_cables_pass_through_is_a_contact_but_one_they_leave_from_is_not() {
    // A tall box above the platform's centre: every cable leans outward, so none passes it.
    let s = scene(
        "[load]\nshape = \"box\"\nhalf_extents = [0.2, 0.2, 1.0]\ntranslation = [0.0, 0.0, 1.0]\n",
    );
    assert!(contacts(&s, &level(0.0, 0.0, 1.0, 60.0)).is_empty());
    // A wide plate just above the platform: all six cables cross it.
    let s = scene(
        "[load]\nshape = \"box\"\nhalf_extents = [2.0, 2.0, 0.02]\ntranslation = [0.0, 0.0, 0.3]\n",
    );
    let c = contacts(&s, &level(0.0, 0.0, 1.0, 60.0));
    assert_eq!(c.len(), 6, "{c:?}");
    assert!(c.iter().all(|x| matches!(x, Contact::CableLoad { .. })));
    // A wide plate 3 cm below the platform: every cable rises from the platform, none meets
    // it (the world skips the exact test for such loads), whatever the robots' angles.
    let s = scene(
        "[load]\nshape = \"box\"\nhalf_extents = [2.0, 2.0, 0.01]\ntranslation = [0.0, 0.0, -0.04]\n",
    );
    for alpha in [10.0, 60.0, 120.0, 170.0] {
        assert!(contacts(&s, &level(0.0, 0.0, 1.0, alpha)).is_empty());
    }
    // A plate through the attachment points themselves: the platform end is left out.
    let s = scene("[load]\nshape = \"box\"\nhalf_extents = [2.0, 2.0, 0.005]\n");
    assert!(contacts(&s, &level(0.0, 0.0, 1.0, 60.0)).is_empty());
}

#[test]
fn mesh_obstacles_are_tested_triangle_by_triangle() {
    let s = scene("[[obstacles]]\nshape = \"mesh\"\nfile = \"../assets/rubble.obj\"\n");
    // The heap is a dome of radius ~1.6 m and height ~1.2 m at the origin.
    assert!(!contacts(&s, &level(0.0, 0.0, 1.0, 60.0)).is_empty());
    assert!(contacts(&s, &level(0.0, 0.0, 3.5, 60.0)).is_empty());
    assert!(contacts(&s, &level(6.0, 0.0, 1.0, 60.0)).is_empty());
}

#[test]
fn cylinders_stand_on_z() {
    let s = scene(
        "[[obstacles]]\nshape = \"cylinder\"\nradius = 0.1\nhalf_height = 3.0\ntranslation = [5.0, 0.0, 3.0]\n",
    );
    // A 6 m pole at x = 5: the platform at x = 5 meets it at any height up to 6 m ...
    assert!(
        contacts(&s, &level(5.0, 0.0, 5.0, 90.0))
            .contains(&Contact::PlatformObstacle { obstacle: 1 })
    );
    // ... but not 2 m beside it (were the pole lying along Y, this would collide).
    assert!(contacts(&s, &level(5.0, 2.5, 3.0, 90.0)).is_empty());
}
