//! Files derived from the variable table stay in step with the code: the committed
//! modelDescription XML, the manifest, and each model's page (docs/models/).

use suspension_fmu::description::html::{
    between_markers, model_list, model_page, MODEL_LIST_MARKERS, VARIABLES_PLACEHOLDER,
};
use suspension_fmu::description::{fmi3, model_description};
use suspension_fmu::models::MODELS;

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
fn committed_manifest_matches_the_code() {
    let path = format!("{ROOT}/modelDescription/models.json");
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == suspension_fmu::description::manifest::manifest(),
        "{path} differs from what the code generates. \
         Run `cargo run --release -- describe` and commit the diff."
    );
}

#[test]
fn model_pages_match_the_code() {
    for entry in MODELS {
        let id = entry.spec.model_identifier;
        let path = format!("{ROOT}/docs/models/{id}.md");
        let page = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            page == model_page(entry.spec),
            "{path} differs from what the code generates from the model's documentation.md \
             and variable table. Run `cargo run --release -- describe` and commit the diff."
        );
    }
}

#[test]
fn readme_lists_every_model() {
    let path = format!("{ROOT}/README.md");
    let readme = std::fs::read_to_string(&path).unwrap_or_default();
    let (begin, end) = MODEL_LIST_MARKERS;
    let generated = between_markers(&readme, begin, end, &model_list());
    assert!(
        generated.as_deref() == Some(readme.as_str()),
        "{path}: the list of FMUs between {begin} and {end} is not the registry's. \
         Run `cargo run --release -- describe` and commit the diff."
    );
}

#[test]
fn every_model_page_has_its_variable_table() {
    for entry in MODELS {
        assert_eq!(
            entry
                .spec
                .documentation
                .matches(VARIABLES_PLACEHOLDER)
                .count(),
            1,
            "{}: documentation.md must say {VARIABLES_PLACEHOLDER} once, where the table goes",
            entry.spec.model_identifier
        );
    }
}
