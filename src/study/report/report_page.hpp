#pragma once
// The frame of the report page (head, inline CSS) and its `clod field` sections. Inside the study
// room only.
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "study/report/report_input.hpp"

namespace clod::study {

/// <!DOCTYPE html> up to <body>, with the inline style sheet.
void page_open(std::back_insert_iterator<std::string> out, const std::string& title);
void page_close(std::back_insert_iterator<std::string> out);

/// One section per `clod field` folder: its tables and, when it drew one, its figure.
void field_sections(std::back_insert_iterator<std::string> out,
                    const std::vector<FieldResults>& fields);

/// Reads a `clod field` folder: summary.json is required (InputError otherwise).
FieldResults read_field_results(const std::filesystem::path& dir);
/// A gnuplot SVG made fit to sit inside HTML: no XML prolog or doctype, no script, no xlink
/// namespace declaration (HTML knows xlink:href without it).
std::string inline_svg(const std::string& svg);

}  // namespace clod::study
