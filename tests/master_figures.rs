//! `aab figures` writes every figure of the bearing study as CSV and PNG.

mod master_support;

use master_support::*;

#[test]
fn figures_are_written_as_csv_and_png() {
    let d = scratch("figures");
    let o = run(&["figures", "--out", d.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let figs = aab_bearing_studies::figures::all_figures().unwrap();
    assert!(!figs.is_empty());
    for f in figs {
        let png = std::fs::read(d.join(format!("{}.png", f.id))).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{}", f.id);
        assert!(
            png.len() > 5000,
            "{}: a drawn chart, not a blank image",
            f.id
        );
        let csv = std::fs::read_to_string(d.join(format!("{}.csv", f.id))).unwrap();
        let points: usize = f.series.iter().map(|s| s.x.len()).sum();
        assert_eq!(
            csv.lines().count(),
            points + 1,
            "{}: header + one row per point",
            f.id
        );
        let first = csv.lines().nth(1).unwrap();
        let cells: Vec<&str> = first.rsplitn(3, ',').collect();
        let y: f64 = cells[0].parse().unwrap();
        assert_eq!(y, f.series[0].y[0], "{}: full precision", f.id);
    }
}
