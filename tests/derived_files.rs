//! Files derived from the variable table stay in step with the code: the committed
//! modelDescription XML and the README's variable table.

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
fn readme_variable_table_matches_the_code() {
    let readme = std::fs::read_to_string(format!("{ROOT}/README.md")).expect("README.md");
    for entry in MODELS {
        let id = entry.spec.model_identifier;
        let begin = format!("<!-- variables:{id} -->\n");
        let end = format!("<!-- /variables:{id} -->");
        let start = readme
            .find(&begin)
            .expect("README has the variable table markers")
            + begin.len();
        let stop = readme[start..].find(&end).expect("closing marker") + start;
        assert_eq!(
            &readme[start..stop],
            markdown_table(entry.spec),
            "README's {id} variable table is out of date: paste `cargo run --release -- variables {id}`"
        );
    }
}
