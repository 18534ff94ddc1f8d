#pragma once
// A study's records on disk: JSON Lines, one record per line, appended and flushed as points
// finish. A crash can leave at most a half-written last line; reading detects it (no newline,
// or text that is not one JSON object) and, when repairing, cuts the file back to its last whole
// line. Any other unreadable line is refused with its file and line.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace galata::study {

struct RecordFile {
  std::vector<nlohmann::json> records;  // in file order
  bool discarded_partial_line = false;
};

// Reads `path` (a missing file has no records). With `repair`, a half-written last line is also
// removed from the file. Throws InputError for a line in the middle that is not a record, or a
// record without a string point_id.
RecordFile ReadRecordFile(const std::string& path, bool repair);

// The *.jsonl files in `folder`, sorted by name; InputError when it is not a folder.
std::vector<std::string> RecordFilesIn(const std::string& folder);

// Sorted by point_id, one point once; throws InputError naming the id recorded twice differently.
std::vector<nlohmann::json> MergeRecords(std::vector<nlohmann::json> records, const std::string& where);

// The streaming form, for studies too large to hold: `visit` sees each whole record with its
// byte offset and length (without the newline) in the file.
using RecordVisitor = std::function<void(const nlohmann::json& record, std::uint64_t offset, std::size_t length)>;
struct RecordScan {
  long records = 0;
  bool discarded_partial_line = false;
};
RecordScan ScanRecordFile(const std::string& path, bool repair, const RecordVisitor& visit);

// The records of `files` sorted by point_id, each point once, written to `records_out` (none when
// empty) with their CSV summary to `summary_out`; returns the number of points. Memory holds one
// (id, file, offset) per record, not the records. Throws InputError for a point recorded twice
// with different contents.
long WriteSorted(const std::vector<std::string>& files, const std::string& records_out, const std::string& summary_out);

// The smallest disk margin alpha of one of a record's loops (over its channels), if it has one.
std::optional<double> LeastDiskMarginAlpha(const nlohmann::json& loop);

// One line per record, compact, '\n'-terminated.
std::string RecordLine(const nlohmann::json& record);

}  // namespace galata::study
