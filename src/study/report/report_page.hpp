#pragma once
// The frame of the report page (head, inline CSS) and its `clod field` sections. Inside the study
// room only.
#include <iterator>
#include <string>
#include <vector>

#include "study/report/report.hpp"

namespace clod::study {

/// <!DOCTYPE html> up to <body>, with the inline style sheet.
void page_open(std::back_insert_iterator<std::string> out, const std::string& title);
void page_close(std::back_insert_iterator<std::string> out);

/// One section per `clod field` folder: its tables and, when it drew one, its figure.
void field_sections(std::back_insert_iterator<std::string> out,
                    const std::vector<FieldResults>& fields);

}  // namespace clod::study
