#pragma once
// NLopt's native result codes mapped onto the shared SolveStatus through ONE table. The codes
// are carried as plain ints so that no NLopt type appears in a public header.
#include <span>

#include "galata/solvers/solve_status.hpp"

namespace galata::solver_nlopt {

struct NloptStatusMapping {
  int native;        // nlopt_result
  const char* name;  // NLopt's own name for it (nlopt_result_to_string)
  SolveStatus status;
};

// Every result NLopt 2.7 can return, each exactly once.
std::span<const NloptStatusMapping> NloptStatusTable();

// The table's status for a native code; a code missing from the table is a numerical failure.
SolveStatus MapNloptStatus(int native);
const char* NloptStatusName(int native);  // "UNKNOWN" for a code missing from the table

}  // namespace galata::solver_nlopt
