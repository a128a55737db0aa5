// Scene input handling on top of Teuchos::ParameterList: reading XML files with includes,
// command-line overrides, strict validation with defaults, and printing the input reference.
#pragma once

#include <Teuchos_ParameterList.hpp>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace plunge {

// Every user-input problem is reported with this; what() is the complete, user-facing message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a Teuchos XML ParameterList file. A string parameter "Include" in any (sub)list names another
// XML file, looked up relative to the including file's directory, then in each searchPath directory in
// order. The included root list is merged into that (sub)list; explicitly set entries win (recursively
// for sublists) and the "Include" entry is removed. Includes nest. A missing or malformed file, an
// include that is not found or an include cycle throws InputError.
Teuchos::RCP<Teuchos::ParameterList> readParameterFile(const std::string& path,
                                                      const std::vector<std::string>& searchPath = {});

// Applies one override "Sublist/Sub-sublist/Parameter Name=VALUE" (split at the first '='; the path at
// '/'; surrounding blanks of names and value are ignored). The value is converted to the type of the
// entry of that name in `valid`; below a pass-through sublist of `valid` the type comes from the entry
// already in `list`, else from a default in `valid`, else it is inferred ({...} Array(double), int, double,
// bool, string).
// Ranges are not checked here: validateAndFillDefaults does that afterwards. Throws InputError for a
// malformed assignment, a path not in `valid`, or a value that does not convert; `list` is then unchanged.
void applyOverride(Teuchos::ParameterList& list, const Teuchos::ParameterList& valid,
                   const std::string& assignment);

// Strict recursive validation of `list` against `valid` (entries with defaults, doc strings and optional
// validators). Unknown names, sublist/parameter mismatches, wrong types and values rejected by a
// validator throw InputError prefixed by `source`; an int given for a double is converted. Missing
// entries and sublists are filled with defaults, and every entry gets the doc string and validator of
// `valid`. Sublists of `valid` with disableRecursiveValidation() are pass-through: user content is kept
// as-is and only missing defaults are added. On failure `list` is left unchanged.
void validateAndFillDefaults(Teuchos::ParameterList& list, const Teuchos::ParameterList& valid,
                             const std::string& source);

// Prints a (validated) list as the input reference, one line per parameter:
//   Name = value   [type]  doc string   (allowed: a, b, c) / (range [min, max])
// and each sublist as a "Name:" header followed by its entries, indented two more spaces.
void printWithDocs(const Teuchos::ParameterList& list, std::ostream& os, int indent = 0);

}  // namespace plunge
