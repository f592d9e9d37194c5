#pragma once
// Text for HTML: Graphviz's HTML-like labels (dot_writer) and the report's page (report/).

#include <string>

namespace aoplan {

// `text` with & < > " written as entities, safe inside an element or a quoted attribute.
[[nodiscard]] std::string html_escaped(const std::string& text);

}  // namespace aoplan
