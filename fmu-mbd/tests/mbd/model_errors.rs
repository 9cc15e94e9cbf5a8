//! Malformed model files: every mistake is an error naming the entry and the field.

use fmu_mbd::{Model, System};

const BODY: &str = "[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n";

fn err(text: &str) -> String {
    Model::from_toml_str(text).unwrap_err().to_string()
}

fn has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

#[test]
fn errors_name_the_entry_and_field() {
    has(&err("[[body]]\nname = \"arm\"\nmass = -1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "mass"]);
    has(&err("[[body]]\nname = \"arm\"\nmass = 0.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "mass"]);
    has(&err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0, -1.0]\n"), &["body 'arm'", "inertia", "positive definite"]);
    has(&err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\nproducts = [2.0, 0.0, 0.0]\n"), &["body 'arm'", "inertia"]);
    has(&err("[[body]]\nname = \"arm\"\nmasss = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "masss"]);
    has(&err(&format!("{BODY}{BODY}")), &["body 'arm'", "already used"]);
    has(&err(&format!("{BODY}[[body.marker]]\nname = \"m\"\nz_axis = [0.0, 2.0, 0.0]\n")), &["body 'arm' marker 'm'", "z_axis", "unit"]);
    has(&err(&format!("{BODY}[[body.marker]]\nname = \"m\"\nquat = [0.5, 0.0, 0.0, 0.0]\n")), &["marker 'm'", "quat"]);
    has(&err(&format!("{BODY}[[marker]]\nname = \"m\"\nbody = \"lever\"\n")), &["marker 'm'", "body", "lever"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"revolute\"\ni = \"ground\"\nj = \"lever\"\n")), &["joint 'j'", "`j`", "no body named 'lever'"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"revolute\"\ni = \"ground.pin\"\nj = \"arm\"\n")), &["joint 'j'", "`i`", "no marker"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"hinge\"\ni = \"ground\"\nj = \"arm\"\n")), &["joint 'j'", "type", "hinge"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"fixed\"\ni = \"ground\"\nj = \"arm\"\ndriver = {{ speed = 1.0 }}\n")), &["joint 'j'", "driver"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"prismatic\"\ni = \"ground\"\nj = \"arm\"\ndriver = {{ speed = 1.0, ramp = [1.0, 0.5] }}\n")), &["joint 'j' driver", "ramp"]);
    has(&err(&format!("{BODY}[[spring_damper]]\nname = \"s\"\ni = \"ground\"\nj = \"arm\"\nstiffness = -5.0\n")), &["spring_damper 's'", "stiffness"]);
    has(&err(&format!("{BODY}[[spring_damper]]\nname = \"arm\"\ni = \"ground\"\nj = \"arm\"\nstiffness = 5.0\n")), &["spring_damper 'arm'", "already used by body 'arm'"]);
    has(&err(&format!("{BODY}[[force]]\nname = \"f\"\nat = \"ground\"\n")), &["force 'f'", "at"]);
    has(&err(&format!("{BODY}coupled = [\"roller\"]\n")), &["body 'arm'", "coupled"]);
    has(&err(&format!("coupled = [\"roller\"]\n{BODY}")), &["coupled", "roller"]);
    has(&err("[[body]]\nname = \"ground\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["reserved"]);
    has(&err("[[body]]\nname = \"a.b\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["name", "a.b"]);
    has(&err("bodies = []\n"), &["bodies"]);
    has(&err("[solver]\nrho_inf = 2.0\n"), &["[solver]", "rho_inf"]);
}

#[test]
fn file_errors_name_the_file() {
    let dir = std::env::temp_dir().join(format!("fmu-mbd-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, "[[body]]\nname = \"arm\"\nmass = -1.0\ninertia = [1.0, 1.0, 1.0]\n").unwrap();
    let e = Model::from_file(&path).unwrap_err().to_string();
    has(&e, &["bad.toml", "body 'arm'", "mass"]);
    let e = Model::from_file(dir.join("missing.toml")).unwrap_err().to_string();
    has(&e, &["missing.toml"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn not_assemblable_names_the_joint() {
    // Two revolutes on parallel axes 1 m apart cannot both hold a body whose pins are 0.5 m apart.
    let text = r#"
[[body]]
name = "link"
mass = 1.0
inertia = [0.1, 0.1, 0.1]
  [[body.marker]]
  name = "a"
  position = [-0.25, 0.0, 0.0]
  [[body.marker]]
  name = "b"
  position = [0.25, 0.0, 0.0]
[[marker]]
name = "p"
body = "ground"
position = [-0.5, 0.0, 0.0]
[[marker]]
name = "q"
body = "ground"
position = [0.5, 0.0, 0.0]
[[joint]]
name = "left"
type = "revolute"
i = "ground.p"
j = "link.a"
[[joint]]
name = "right"
type = "revolute"
i = "ground.q"
j = "link.b"
"#;
    let e = System::new(Model::from_toml_str(text).unwrap()).unwrap_err().to_string();
    has(&e, &["assembly", "joint '"]);
}

#[test]
fn params_list_and_override() {
    let mut m = Model::from_toml_str(crate::press_roller::PRESS_ROLLER).unwrap();
    let names: Vec<String> = m.param_names().into_iter().map(|p| p.name).collect();
    for n in ["carriage.mass", "travel.speed", "downforce.stiffness", "downforce.damping", "downforce.free_length", "downforce.preload", "mbd.dt_max", "mbd.rho_inf"] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
    let info = m.param_names().into_iter().find(|p| p.name == "travel.speed").unwrap();
    assert_eq!((info.unit, info.value), (Some("m/s"), 2.0));
    m.set_param("downforce.stiffness", 4000.0).unwrap();
    assert_eq!(m.springs[0].stiffness, 4000.0);
    assert!(m.set_param("carriage.mass", 0.0).unwrap_err().to_string().contains("carriage.mass"));
    assert!(m.set_param("downforce.stiffness", -1.0).is_err());
    assert!(m.set_param("mbd.rho_inf", 1.5).is_err());
    assert!(m.set_param("nothing.here", 1.0).unwrap_err().to_string().contains("nothing.here"));
}

#[test]
fn wrong_types_name_the_field() {
    let e = err("[[body]]\nname = \"arm\"\nmass = \"heavy\"\ninertia = [1.0, 1.0, 1.0]\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "mass"]);
    let e = err("[[body]]\nname = \"arm\"\nmass = 1.0\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "inertia"]);
    let e = err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0]\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "inertia"]);
}
