//! URDF conversion against hand-computed values: joint-origin roll-pitch-yaw (directly on the
//! base and composed through a fixed joint), an inertial's own rpy (`R I Rᵀ`), and fixed-joint
//! merging (combined CM and the parallel-axis term `m (|d|² 1 − d dᵀ)`). The expectations use
//! plain arithmetic on arrays, not the code under test.

use super::assembly::assemble;
use super::place::Place;
use super::urdf::Tree;
use super::user::RobotKeys;
use crate::robot::{Inertia, Robot};

type M3 = [[f64; 3]; 3];

const FRAC_PI_2: f64 = std::f64::consts::FRAC_PI_2;

/// Base: 10 kg with its CM at (0.1, 0, 0). Arm `a`: `j1` (origin rpy 0.3, −0.2, 0.5) to `l1`,
/// whose inertial has rpy 0.4, 0.5, 0.6. Arm `b`: `k1` to `m1`, which carries `lump` (3 kg)
/// on the fixed joint `weld` (yaw 90°), and `k2` hangs on `lump`.
const URDF: &str = r#"<robot name="hand">
  <link name="base">
    <inertial><origin xyz="0.1 0 0"/><mass value="10"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <origin xyz="1 0 0" rpy="0.3 -0.2 0.5"/><axis xyz="0 0 1"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.1 0.2 0.3" rpy="0.4 0.5 0.6"/><mass value="2"/>
      <inertia ixx="0.3" iyy="0.4" izz="0.5" ixy="0.01" ixz="0.02" iyz="0.03"/></inertial>
  </link>
  <joint name="k1" type="continuous">
    <parent link="base"/><child link="m1"/>
    <origin xyz="-1 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="m1">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/>
      <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="m1"/><child link="lump"/>
    <origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="lump">
    <inertial><origin xyz="0 0.1 0.2"/><mass value="3"/>
      <inertia ixx="0.1" iyy="0.2" izz="0.3" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="k2" type="continuous">
    <parent link="lump"/><child link="m2"/>
    <origin xyz="0.3 0 0" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/>
  </joint>
  <link name="m2">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>"#;

const TOML: &str = r#"
urdf = "hand.urdf"
[arms]
a = "j1"
b = "k1"
[motor]
J = 1e-5
b = 1e-4
K = 0.01
R = 1.0
L = 0.01
N = 1.0
"#;

fn robot() -> Robot {
    let parsed = urdf_rs::read_from_string(URDF).unwrap();
    let urdf = Place {
        file: "hand.urdf",
        text: URDF,
    };
    let settings = Place {
        file: "hand.toml",
        text: TOML,
    };
    let keys: RobotKeys = toml::from_str(TOML).unwrap();
    let tree = Tree::new(&parsed, &urdf).unwrap();
    assemble(&keys, &tree, &parsed, &settings, &urdf).unwrap()
}

fn mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                c[i][j] += a[i][k] * b[k][j];
            }
        }
    }
    c
}

fn transpose(a: &M3) -> M3 {
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = a[j][i];
        }
    }
    t
}

fn apply(a: &M3, v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}

/// URDF's rpy: fixed axes x, then y, then z, `R = Rz(yaw) Ry(pitch) Rx(roll)`.
fn rpy(r: f64, p: f64, y: f64) -> M3 {
    let rx = [
        [1.0, 0.0, 0.0],
        [0.0, r.cos(), -r.sin()],
        [0.0, r.sin(), r.cos()],
    ];
    let ry = [
        [p.cos(), 0.0, p.sin()],
        [0.0, 1.0, 0.0],
        [-p.sin(), 0.0, p.cos()],
    ];
    let rz = [
        [y.cos(), -y.sin(), 0.0],
        [y.sin(), y.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ];
    mul(&rz, &mul(&ry, &rx))
}

fn tensor(i: &Inertia) -> M3 {
    [[i.xx, i.xy, i.xz], [i.xy, i.yy, i.yz], [i.xz, i.yz, i.zz]]
}

fn add(a: &M3, b: &M3) -> M3 {
    let mut c = *a;
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] += b[i][j];
        }
    }
    c
}

/// `m (|d|² 1 − d dᵀ)`, written out.
fn steiner(m: f64, d: [f64; 3]) -> M3 {
    let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = m * (if i == j { dd } else { 0.0 } - d[i] * d[j]);
        }
    }
    t
}

fn assert_close(what: &str, got: &[f64], want: &[f64]) {
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-12, "{what}: got {got:?}, want {want:?}");
    }
}

fn assert_matrix(what: &str, got: &M3, want: &M3) {
    assert_close(what, got.as_flattened(), want.as_flattened());
}

fn rotation_of(r: nalgebra::Rotation3<f64>) -> M3 {
    let m = r.matrix();
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[(i, j)]))
}

#[test]
fn a_joint_origin_on_the_base_keeps_its_rpy_moved_to_the_base_cm() {
    let robot = robot();
    let j1 = &robot.arms[0].joints[0];
    assert_eq!(j1.origin.rpy, [0.3, -0.2, 0.5]);
    assert_close("j1 origin xyz", &j1.origin.xyz, &[1.0 - 0.1, 0.0, 0.0]);
    assert_matrix(
        "j1 origin rotation",
        &rotation_of(j1.origin.rotation()),
        &rpy(0.3, -0.2, 0.5),
    );
}

#[test]
fn a_joint_behind_a_fixed_joint_gets_the_composed_frame() {
    let robot = robot();
    let k2 = &robot.arms[1].joints[1];
    let weld = rpy(0.0, 0.0, FRAC_PI_2);
    let translation = apply(&weld, [0.3, 0.0, 0.0]);
    assert_close(
        "k2 origin xyz",
        &k2.origin.xyz,
        &[0.5 + translation[0], translation[1], translation[2]],
    );
    assert_matrix(
        "k2 origin rotation",
        &rotation_of(k2.origin.rotation()),
        &mul(&weld, &rpy(0.1, 0.2, 0.3)),
    );
}

#[test]
fn an_inertial_rpy_turns_the_tensor_into_the_link_frame() {
    let robot = robot();
    let link = &robot.arms[0].joints[0].link;
    let r = rpy(0.4, 0.5, 0.6);
    let written = [[0.3, 0.01, 0.02], [0.01, 0.4, 0.03], [0.02, 0.03, 0.5]];
    assert_eq!(link.mass, 2.0);
    assert_close("l1 cm", &link.cm, &[0.1, 0.2, 0.3]);
    assert_matrix(
        "l1 inertia",
        &tensor(&link.inertia),
        &mul(&r, &mul(&written, &transpose(&r))),
    );
}

#[test]
fn a_fixed_child_merges_with_the_parallel_axis_term() {
    let robot = robot();
    let link = &robot.arms[1].joints[0].link;
    // lump's CM in m1's frame: the weld's offset plus its 90° yaw applied to (0, 0.1, 0.2)
    let lump_cm = [0.5 - 0.1, 0.0, 0.2];
    let m1_cm = [0.2, 0.0, 0.0];
    let cm = [0, 1, 2].map(|i| (2.0 * m1_cm[i] + 3.0 * lump_cm[i]) / 5.0);
    let d = |p: [f64; 3]| [p[0] - cm[0], p[1] - cm[1], p[2] - cm[2]];
    // the 90° yaw swaps the lump's xx and yy
    let lump = [[0.2, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.3]];
    let m1 = [[0.01, 0.0, 0.0], [0.0, 0.02, 0.0], [0.0, 0.0, 0.03]];
    let want = add(
        &add(&m1, &steiner(2.0, d(m1_cm))),
        &add(&lump, &steiner(3.0, d(lump_cm))),
    );
    assert_eq!(link.mass, 5.0);
    assert_close("m1 + lump cm", &link.cm, &cm);
    assert_matrix("m1 + lump inertia", &tensor(&link.inertia), &want);
    assert!(want[0][2].abs() > 0.01, "the case has an xz product");
}
