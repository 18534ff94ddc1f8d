#pragma once
// Reads manifest.txt, the list of the malformed-input corpus: one tab-separated line per file
// (path relative to this folder, line or `-`, key or `-`, a fragment of the problem, a note).
// Used by the loaders' unit tests and the CLI's integration tests alike.
#include <cctype>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace galata::corpus {

struct Entry {
  std::string file;     // relative to the corpus folder, e.g. "system/tag-str.yaml"
  std::string kind;     // its folder: "model", "system" or "riccati"
  int line = 0;         // 0: the message names no line
  std::string key;      // "" for a problem of the document
  std::string problem;  // a fragment of the message
  std::string note;

  // `<path>:<line>: <key>: ` as galata::InputError prints it for the file at `path`.
  std::string Prefix(const std::string& path) const {
    return path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
           (key.empty() ? std::string("(document)") : key) + ": ";
  }
  // A gtest parameter name: "system_tag_str".
  std::string TestName() const {
    std::string name;
    for (char c : file.substr(0, file.rfind('.')))
      name += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
    return name;
  }
};

// gtest prints a parameter by its file, not as bytes.
inline void PrintTo(const Entry& e, std::ostream* os) { *os << e.file; }

inline std::vector<Entry> ReadManifest(const std::string& corpus_dir) {
  std::ifstream in(corpus_dir + "/manifest.txt");
  if (!in) throw std::runtime_error("cannot open " + corpus_dir + "/manifest.txt");
  std::vector<Entry> entries;
  int number = 0;
  for (std::string text; std::getline(in, text);) {
    ++number;
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(text);
    for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
    if (fields.size() != 5)
      throw std::runtime_error("manifest.txt:" + std::to_string(number) + ": expected 5 tab-separated fields");
    Entry e;
    e.file = fields[0];
    e.kind = e.file.substr(0, e.file.find('/'));
    e.line = fields[1] == "-" ? 0 : std::stoi(fields[1]);
    e.key = fields[2] == "-" ? "" : fields[2];
    e.problem = fields[3];
    e.note = fields[4];
    entries.push_back(e);
  }
  return entries;
}

}  // namespace galata::corpus
