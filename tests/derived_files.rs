//! Files derived from the variable table stay in step with the code: the committed
//! modelDescription XML and each model page's variable table (docs/models/).

use suspension_fmu::description::{fmi3, html::markdown_table, model_description};
use suspension_fmu::model::MODELS;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

#[test]
fn committed_model_descriptions_match_the_code() {
    for entry in MODELS {
        let id = entry.spec.model_identifier;
        for (path, generated) in [
            (
                format!("{ROOT}/modelDescription/{id}.xml"),
                model_description(entry.spec),
            ),
            (
                format!("{ROOT}/modelDescription/fmi3/{id}.xml"),
                fmi3::model_description(entry.spec),
            ),
        ] {
            let committed = std::fs::read_to_string(&path).unwrap_or_default();
            let generated = generated.expect("the XML serialises");
            assert!(
                committed == generated,
                "{path} differs from what the code generates: the interface changed. \
                 Run `cargo run --release -- describe` and commit the diff."
            );
        }
    }
}

#[test]
fn model_pages_variable_tables_match_the_code() {
    for entry in MODELS {
        let id = entry.spec.model_identifier;
        let path = format!("{ROOT}/docs/models/{id}.md");
        let page = std::fs::read_to_string(&path).unwrap_or_default();
        let begin = format!("<!-- variables:{id} -->\n");
        let end = format!("<!-- /variables:{id} -->");
        let start = page
            .find(&begin)
            .unwrap_or_else(|| panic!("{path} has no {begin:?} marker"))
            + begin.len();
        let stop = page[start..].find(&end).expect("closing marker") + start;
        assert_eq!(
            &page[start..stop],
            markdown_table(entry.spec),
            "{path}: the variable table is out of date: paste `cargo run --release -- variables {id}`"
        );
    }
}
