//! Writes `modelDescription/<Model>.xml` (FMI 2.0) for every model from its variable table,
//! `modelDescription/RANGES.md`, the table of the admissible ranges by quantity, and the FMI 3.0
//! `modelDescription/fmi3/<Model>.xml` and `modelDescription/fmi3/<Model>.terminalsAndIcons.xml`.
fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "modelDescription".into());
    std::fs::create_dir_all(&dir).expect("create output folder");
    for (name, xml) in gearfmu::fmi2::model_description::all() {
        let path = format!("{dir}/{name}.xml");
        std::fs::write(&path, xml).expect("write modelDescription");
        println!("wrote {path}");
    }
    let path = format!("{dir}/RANGES.md");
    std::fs::write(&path, gearfmu::models::ranges::markdown()).expect("write RANGES.md");
    println!("wrote {path}");
    let dir3 = format!("{dir}/fmi3");
    std::fs::create_dir_all(&dir3).expect("create output folder");
    for (name, xml) in gearfmu::fmi3::model_description::all() {
        let path = format!("{dir3}/{name}.xml");
        std::fs::write(&path, xml).expect("write FMI 3.0 modelDescription");
        println!("wrote {path}");
    }
    for (name, xml) in gearfmu::fmi3::terminals::all() {
        let path = format!("{dir3}/{name}.terminalsAndIcons.xml");
        std::fs::write(&path, xml).expect("write terminalsAndIcons");
        println!("wrote {path}");
    }
}
