//! The cost of writing one recorded row to a CSV (issue 24, the demo's CPU time): a row of the
//! demo's whirl cases (time and 24 Float signals: positions, contact forces, bearing travel,
//! the rotor's in-step peaks and validity flags, control forces), values of every magnitude a
//! run records, zeros among them (no contact).
//! - `csv_row/std_string_per_value`: the writer as it was, each value through std's `{:?}` into
//!   a `String` of its own, appended to a line `String` made per row;
//! - `csv_row/csv_sink`: `aab_master::CsvSink::row` (zmij's digits re-laid as std's `{:?}`,
//!   one line buffer for all rows), the same bytes.
//!
//! Both write to a buffered file in a temporary directory. `cargo bench --bench csv_row`.

use std::io::{BufWriter, Write};

use aab_master::{CsvSink, Sink, TempDir, Value, VarRef};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

/// Rows of the demo's kind: 24 signals per row, a run's worth of rows varying smoothly.
fn rows(n: usize) -> Vec<(f64, Vec<Value>)> {
    (0..n)
        .map(|i| {
            let t = i as f64 * 1e-5;
            let v = (0..24)
                .map(|j| {
                    let s = (t * (300.0 + 37.0 * j as f64)).sin();
                    Value::Float(match j % 6 {
                        0 => 2e-4 * s,
                        1 => 1.5e3 * s.max(0.0),
                        2 => 3e-5 * s,
                        3 => 0.0,
                        4 => 2.6e4 * s * s,
                        _ => 0.7 * s,
                    })
                })
                .collect();
            (t, v)
        })
        .collect()
}

fn csv_row(c: &mut Criterion) {
    let data = rows(1000);
    let dir = TempDir::new("aab-bench-csv").expect("a temporary directory");
    let names: Vec<VarRef> = (0..24)
        .map(|j| VarRef {
            component: "rotor".into(),
            variable: format!("v{j}"),
        })
        .collect();
    let mut g = c.benchmark_group("csv_row");
    g.bench_function("std_string_per_value", |b| {
        let f = std::fs::File::create(dir.path().join("old.csv")).expect("a file");
        let mut out = BufWriter::new(f);
        let mut k = 0;
        b.iter(|| {
            let (time, values) = &data[k % data.len()];
            k += 1;
            let mut line = format!("{time:?}");
            for v in values {
                line.push(',');
                line.push_str(&v.to_string());
            }
            line.push('\n');
            out.write_all(black_box(line.as_bytes())).expect("written");
        })
    });
    g.bench_function("csv_sink", |b| {
        let mut sink = CsvSink::create(&dir.path().join("new.csv")).expect("a file");
        sink.header(&names).expect("written");
        let mut k = 0;
        b.iter(|| {
            let (time, values) = &data[k % data.len()];
            k += 1;
            sink.row(*time, black_box(values)).expect("written");
        })
    });
    g.finish();
}

criterion_group!(benches, csv_row);
criterion_main!(benches);
