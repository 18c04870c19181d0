//! Tests of the sweep engine.

use super::*;
use crate::spec;

#[test]
fn fnv1a64_known_vectors() {
    assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
}

#[test]
fn canonical_json_sorts_keys() {
    let v = serde_json::json!({"b": 1, "a": {"d": [1, "x"], "c": null}});
    let mut s = String::new();
    canonical_json(&v, &mut s);
    assert_eq!(s, r#"{"a":{"c":null,"d":[1,"x"]},"b":1}"#);
}

#[test]
fn index_ranges_compress() {
    assert_eq!(index_ranges(&[0, 1, 2, 3, 7, 9, 10]), "0-3, 7, 9-10");
    assert_eq!(index_ranges(&[5]), "5");
    assert_eq!(index_ranges(&[]), "");
}

#[test]
fn csv_fields_quote_and_split_back() {
    assert_eq!(csv_field("plain"), "plain");
    assert_eq!(csv_field("a,b"), "\"a,b\"");
    assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    let line = format!("1,{},{}", csv_field("a,b"), csv_field("q\"x"));
    assert_eq!(split_csv_line(&line), vec!["1", "a,b", "q\"x"]);
}

#[test]
fn grid_ends_are_exact_and_interior_is_clean() {
    let v = grid_values(0.0, 1.0, 11, false);
    assert_eq!(v.len(), 11);
    assert_eq!(spec::format_float(v[3]), "0.3");
    assert_eq!(v[10].to_bits(), 1.0f64.to_bits());
    let l = grid_values(1.0, 1000.0, 4, true);
    assert_eq!(
        l.iter().map(|x| spec::format_float(*x)).collect::<Vec<_>>(),
        ["1.0", "10.0", "100.0", "1000.0"]
    );
    assert_eq!(grid_values(5.0, 9.0, 1, false), vec![5.0]);
}

#[test]
fn chunk_file_names() {
    assert!(is_chunk_file_name("chunk-000003.csv"));
    assert!(is_chunk_file_name("chunk-1234567.csv"));
    assert!(!is_chunk_file_name(".chunk-000003.csv.tmp-12-ab-0"));
    assert!(!is_chunk_file_name("chunk-.csv"));
    assert!(!is_chunk_file_name("sweep.csv"));
}

fn plan() -> SweepPlan {
    SweepPlan::new(
        "test",
        vec![],
        vec![Vary::parse("contact.conformity=20,30").expect("vary")],
        FrequencyAxis::Grid {
            start_hz: 10.0,
            stop_hz: 100.0,
            points: 2,
            spacing: FrequencySpacing::Log,
        },
        1,
    )
    .expect("plan")
}

#[test]
fn footer_round_trip_and_damage() {
    let p = plan();
    let fp = "fnv1a64:0000000000000001";
    let mut text = p.csv_header();
    text.push_str("0,20.0,1e1,y,2e2,0e0,2e2,0e0\n");
    let footer = chunk_footer(0, &p.chunk_cases(0), 1, text.as_bytes(), fp);
    let full = format!("{text}{footer}");
    assert_eq!(
        check_chunk(&full, 0, &p, fp),
        Ok("0,20.0,1e1,y,2e2,0e0,2e2,0e0\n")
    );
    assert!(check_chunk(&full, 1, &p, fp).is_err(), "wrong chunk index");
    assert!(
        check_chunk(&full, 0, &p, "fnv1a64:2").is_err(),
        "other sweep"
    );
    assert!(check_chunk(&text, 0, &p, fp).is_err(), "no footer");
    assert!(check_chunk(&full[..full.len() - 5], 0, &p, fp).is_err());
    let edited = full.replacen("2e2", "3e2", 1);
    assert!(check_chunk(&edited, 0, &p, fp).is_err(), "hash");
}
