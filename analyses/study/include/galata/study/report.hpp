#pragma once
// A study's report: one self-contained HTML page (no script, no external file) with the envelope
// maps as inline SVG and the table of the points that were not analysed. Read from the record
// files of a study folder, streamed; the page depends on the records only (sorted by index), so
// the same records give the same bytes.
#include <string>
#include <vector>

namespace galata::study {

struct ReportOptions {
  std::string title;        // empty: the folder's name
  long max_failure_rows = 2000;  // the table lists the first failures by point_id, and says how many more
  int max_cells_per_axis = 120;  // a sweep with more distinct values on an axis is binned
};

struct ReportSummary {
  long points = 0, analysed = 0, failed = 0;
  std::vector<std::string> axes;  // the condition keys mapped: x first, then y (at most two)
  std::vector<std::string> maps;  // the ids of the maps drawn ("map-disk-margin", ...)
};

// Writes the page for the records in `folder` (every *.jsonl) to `html_path`, through a
// temporary file renamed at the end (no partial page). Throws InputError for records that cannot
// be read, or a folder without a record.
ReportSummary WriteStudyReport(const std::string& folder, const std::string& html_path, const ReportOptions& options = {});

}  // namespace galata::study
