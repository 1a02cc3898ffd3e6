//! Print the parameter table (FMU name, field, unit, default, bounds) as Markdown:
//! `cargo run -p aab-rotor --example params_table`.
fn main() {
    println!("| FMU name | field | unit | default | min | max | description |");
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    for p in aab_rotor::PARAMETERS {
        let first = p.description.lines().collect::<Vec<_>>().join(" ");
        println!(
            "| `{}` | `{}` | {} | {:e} | {:e} | {:e} | {} |",
            p.name, p.field, p.unit, p.default, p.min, p.max, first
        );
    }
}
