// Scene parameter reading (with includes), command-line overrides, validation and the input reference.
#include "io/ParameterTools.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <optional>
#include <sstream>
#include <system_error>

namespace plunge {
namespace {

namespace fs = std::filesystem;
using Teuchos::any;
using Teuchos::ParameterEntry;
using Teuchos::ParameterEntryValidator;
using Teuchos::ParameterList;

const std::string kIncludeName = "Include";

// ---------------------------------------------------------------------------------------------------
// Text helpers

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// Collapses every run of whitespace (newlines included) into one space, so text fits on one line.
std::string oneLine(const std::string& text) {
  std::string out;
  bool pendingBlank = false;
  for (const char c : trimmed(text)) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      pendingBlank = true;
      continue;
    }
    if (pendingBlank) out += ' ';
    out += c;
    pendingBlank = false;
  }
  return out;
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : separator) + items[i];
  return out;
}

// Parameter paths are written "A/B/Name"; the root list contributes nothing.
std::string joinPath(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "/" + name;
}

// Teuchos exception texts carry the throw site ("file.cpp:50:\n\nThrow number = 2\n\nThrow test that
// evaluated to true: ...\n\n<message>") or end in "Throw number = N"; users only need the message.
std::string teuchosMessage(const std::exception& error) {
  std::string text = error.what();
  if (const auto test = text.find("Throw test that evaluated to true:"); test != std::string::npos) {
    const auto body = text.find("\n\n", test);
    text = body == std::string::npos ? "" : text.substr(body);
  }
  if (const auto number = text.find("Throw number ="); number != std::string::npos) {
    const auto lineEnd = text.find('\n', number);
    text.erase(number, lineEnd == std::string::npos ? std::string::npos : lineEnd - number);
  }
  return oneLine(text);
}

// ---------------------------------------------------------------------------------------------------
// Names and suggestions

// Levenshtein distance, used to suggest the intended name for a misspelt one.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];  // distance of a[0, i-1) to b[0, j-1)
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> sortedNames(const ParameterList& list) {
  std::vector<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it) names.push_back(list.name(it));
  std::sort(names.begin(), names.end());
  return names;
}

// The allowed name closest to `name`, ignoring case, if it is at most two edits away.
std::optional<std::string> closestName(const std::string& name, const std::vector<std::string>& allowed) {
  constexpr std::size_t maxDistance = 2;
  std::optional<std::string> best;
  std::size_t bestDistance = maxDistance + 1;
  for (const auto& candidate : allowed) {
    const std::size_t distance = editDistance(lowercase(name), lowercase(candidate));
    if (distance < bestDistance) {
      best = candidate;
      bestDistance = distance;
    }
  }
  return best;
}

// "unknown parameter 'A/B/Name'. Allowed in 'A/B': X, Y. Did you mean 'X'?"
std::string unknownNameMessage(const std::string& name, const std::string& path, const ParameterList& valid) {
  const auto allowed = sortedNames(valid);
  std::string message = "unknown parameter '" + joinPath(path, name) + "'. Allowed " +
                        (path.empty() ? "at top level" : "in '" + path + "'") + ": " +
                        (allowed.empty() ? "(none)" : joined(allowed, ", "));
  if (const auto suggestion = closestName(name, allowed)) message += ". Did you mean '" + *suggestion + "'?";
  return message;
}

// ---------------------------------------------------------------------------------------------------
// Entries, values and validators

// Reads a sublist entry without marking it "used" (Teuchos tracks reads; the user's list must not change).
const ParameterList& asList(const ParameterEntry& entry) {
  return Teuchos::any_cast<ParameterList>(entry.getAny(false));
}

std::string typeName(const ParameterEntry& entry) {
  return entry.isList() ? "sublist" : entry.getAny(false).typeName();
}

// Shortest text that reads back as the same double (an ostream would round to 6 digits).
std::string formatDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string formatValue(const any& value) {
  if (value.type() == typeid(double)) return formatDouble(Teuchos::any_cast<double>(value));
  if (value.type() == typeid(bool)) return Teuchos::any_cast<bool>(value) ? "true" : "false";
  if (value.type() == typeid(Teuchos::Array<double>)) {  // "{0, -9.81}", as a user writes it
    std::string text = "{";
    for (const double x : Teuchos::any_cast<Teuchos::Array<double>>(value))
      text += (text.size() > 1 ? ", " : "") + formatDouble(x);
    return text + "}";
  }
  std::ostringstream os;
  os << value;
  return os.str();
}

// "a, b, c" for validators that accept a fixed set of strings (string-to-integral, StringValidator).
std::optional<std::string> allowedStrings(const ParameterEntryValidator& validator) {
  const auto strings = validator.validStringValues();
  if (strings.is_null()) return std::nullopt;
  return joined(std::vector<std::string>(strings->begin(), strings->end()), ", ");
}

template <class T>
std::optional<std::string> rangeOf(const ParameterEntryValidator& validator) {
  const auto* numbers = dynamic_cast<const Teuchos::EnhancedNumberValidator<T>*>(&validator);
  if (numbers == nullptr || !(numbers->hasMin() || numbers->hasMax())) return std::nullopt;
  const std::string low = numbers->hasMin() ? formatValue(any(numbers->getMin())) : "-inf";
  const std::string high = numbers->hasMax() ? formatValue(any(numbers->getMax())) : "inf";
  return "[" + low + ", " + high + "]";
}

// "[min, max]" for a bounded EnhancedNumberValidator of the scalar types scenes use.
std::optional<std::string> numberRange(const ParameterEntryValidator& validator) {
  if (auto range = rangeOf<double>(validator)) return range;
  if (auto range = rangeOf<int>(validator)) return range;
  return rangeOf<long long>(validator);
}

// What a validator accepts, for an error message: its strings, its range, else its own message.
std::string acceptedText(const ParameterEntryValidator& validator, const std::exception& rejection) {
  if (const auto strings = allowedStrings(validator)) return "allowed values are " + *strings;
  if (const auto range = numberRange(validator)) return "allowed range is " + *range;
  return teuchosMessage(rejection);
}

// "   (allowed: a, b)" or "   (range [min, max])" for a parameter's validator, else nothing.
std::string validatorNote(const ParameterEntry& entry) {
  const auto validator = entry.validator();
  if (validator.is_null()) return "";
  if (const auto strings = allowedStrings(*validator)) return "   (allowed: " + *strings + ")";
  if (const auto range = numberRange(*validator)) return "   (range " + *range + ")";
  return "";
}

// An entry holding `value` with the doc string and validator of the corresponding `valid` entry.
ParameterEntry documentedEntry(const any& value, const ParameterEntry& validEntry, bool isDefault) {
  ParameterEntry entry;
  entry.setAnyValue(value, isDefault);
  entry.setDocString(validEntry.docString());
  entry.setValidator(validEntry.validator());
  return entry;
}

// ---------------------------------------------------------------------------------------------------
// Validation

// Teuchos 13.2 has no accessor for the flag set by disableRecursiveValidation(), so probe it: Teuchos's
// own validation looks inside the sublist (and rejects an unknown name there) only if the flag is unset.
bool isPassThrough(const ParameterList& valid, const std::string& sublistName) {
  ParameterList probe;
  probe.sublist(sublistName).set("plunge pass-through probe", 0);
  try {
    probe.validateParameters(valid, /*depth=*/1);
    return true;
  } catch (const Teuchos::Exceptions::InvalidParameter&) {
    return false;
  }
}

// Adds the entries of `source` that `target` lacks, recursing into sublists present in both; entries
// already in `target` win, whatever their type.
void mergeMissing(ParameterList& target, const ParameterList& source) {
  for (auto it = source.begin(); it != source.end(); ++it) {
    const std::string& name = source.name(it);
    const ParameterEntry& entry = source.entry(it);
    if (!target.isParameter(name)) {
      target.setEntry(name, entry);
    } else if (entry.isList() && target.isSublist(name)) {
      mergeMissing(target.sublist(name, true), asList(entry));
    }
  }
}

// Checks a user value against its `valid` entry; an int given for a double is converted silently
// (XML authors write value="1").
ParameterEntry checkedValue(const ParameterEntry& given, const ParameterEntry& validEntry,
                            const std::string& parentPath, const std::string& name, const std::string& source) {
  const std::string path = joinPath(parentPath, name);
  const any& expected = validEntry.getAny(false);
  any value = given.getAny(false);
  if (expected.type() == typeid(double) && value.type() == typeid(int)) {
    value = any(static_cast<double>(Teuchos::any_cast<int>(value)));
  }
  if (value.type() != expected.type()) {
    throw InputError(source + ": parameter '" + path + "' has type " + value.typeName() + ", expected " +
                     expected.typeName());
  }
  ParameterEntry checked = documentedEntry(value, validEntry, /*isDefault=*/false);
  if (const auto validator = validEntry.validator(); !validator.is_null()) {
    try {
      validator->validate(checked, name, parentPath);
    } catch (const std::exception& rejection) {
      throw InputError(source + ": parameter '" + path + "' = " + formatValue(value) + ": " +
                       acceptedText(*validator, rejection));
    }
  }
  return checked;
}

void fillLevel(const ParameterList& given, const ParameterList& valid, const std::string& path,
               const std::string& source, ParameterList& out);

// Produces sublist `name` of `valid` in `out` from the user's entry `given` (null if absent).
void fillSublist(const ParameterEntry* given, const ParameterList& valid, const std::string& name,
                 const std::string& path, const std::string& source, ParameterList& out) {
  const std::string subPath = joinPath(path, name);
  if (given != nullptr && !given->isList()) {
    throw InputError(source + ": '" + subPath + "' must be a sublist, but a " + typeName(*given) +
                     " value was given");
  }
  const ParameterList none;
  const ParameterList& givenList = given != nullptr ? asList(*given) : none;
  const ParameterList& validList = valid.sublist(name);
  ParameterList& result = out.sublist(name, false, valid.getEntry(name).docString());
  if (isPassThrough(valid, name)) {
    // Its consumer (Belos, Ifpack2, MueLu) validates the keys; only add the defaults the user left out.
    mergeMissing(result, givenList);
    mergeMissing(result, validList);
  } else {
    fillLevel(givenList, validList, subPath, source, result);
  }
}

// Validates one (sub)list level and fills in defaults, writing the entries to `out` in `valid`'s order.
void fillLevel(const ParameterList& given, const ParameterList& valid, const std::string& path,
               const std::string& source, ParameterList& out) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    if (!valid.isParameter(given.name(it))) {
      throw InputError(source + ": " + unknownNameMessage(given.name(it), path, valid));
    }
  }
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const std::string& name = valid.name(it);
    const ParameterEntry& validEntry = valid.entry(it);
    const ParameterEntry* givenEntry = given.getEntryPtr(name);
    if (validEntry.isList()) {
      fillSublist(givenEntry, valid, name, path, source, out);
    } else if (givenEntry == nullptr) {
      out.setEntry(name, documentedEntry(validEntry.getAny(false), validEntry, /*isDefault=*/true));
    } else if (givenEntry->isList()) {
      throw InputError(source + ": '" + joinPath(path, name) + "' must be a parameter of type " +
                       typeName(validEntry) + ", but a sublist was given");
    } else {
      out.setEntry(name, checkedValue(*givenEntry, validEntry, path, name, source));
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Files and includes

// Reads one XML file as written, includes unresolved.
Teuchos::RCP<ParameterList> readXml(const fs::path& file) {
  std::error_code ignored;
  if (!fs::is_regular_file(file, ignored)) throw InputError(file.string() + ": parameter file not found");
  try {
    // getParametersFromXmlFile drops the root list's name; keep it (it names a preset's sublist).
    Teuchos::FileInputSource source(file.string());
    const Teuchos::XMLObject xml = source.getObject();
    auto list = Teuchos::getParametersFromXmlFile(file.string());
    if (xml.hasAttribute("name")) list->setName(xml.getAttribute("name"));
    return list;
  } catch (const std::exception& error) {
    throw InputError(file.string() + ": cannot read parameter file: " + teuchosMessage(error));
  }
}

std::vector<std::string> sublistNames(const ParameterList& list) {
  std::vector<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it) {
    if (list.entry(it).isList()) names.push_back(list.name(it));
  }
  return names;
}

// Reads a file and, recursively, the files it includes; `chain_` holds the files being read, to
// detect include cycles.
class IncludeReader {
 public:
  explicit IncludeReader(const std::vector<std::string>& searchPath) : searchPath_(searchPath) {}

  Teuchos::RCP<ParameterList> read(const fs::path& file) {
    auto list = readXml(file);
    chain_.push_back(fs::weakly_canonical(file));
    resolve(*list, file, "");
    chain_.pop_back();
    return list;
  }

 private:
  // Resolves the includes of `list` (at `path` inside `file`) and of its sublists.
  void resolve(ParameterList& list, const fs::path& file, const std::string& path) {
    // Sublists first: their own includes are nearer to them than this level's and so take precedence.
    for (const auto& name : sublistNames(list)) resolve(list.sublist(name, true), file, joinPath(path, name));
    if (!list.isType<std::string>(kIncludeName)) return;

    const std::string includePath = joinPath(path, kIncludeName);
    const std::string include = list.get<std::string>(kIncludeName);
    const fs::path includedFile = locate(include, file, includePath);
    if (std::find(chain_.begin(), chain_.end(), fs::weakly_canonical(includedFile)) != chain_.end()) {
      throw InputError(file.string() + ": parameter '" + includePath + "' = '" + include +
                       "' makes an include cycle: " + cycleText(includedFile));
    }
    list.remove(kIncludeName);
    mergeMissing(list, *read(includedFile));
  }

  // Looks `include` up next to the including `file`, then in each search directory.
  fs::path locate(const std::string& include, const fs::path& file, const std::string& includePath) const {
    std::vector<fs::path> candidates{file.parent_path() / include};
    for (const auto& dir : searchPath_) candidates.push_back(fs::path(dir) / include);
    std::vector<std::string> searched;
    for (const auto& candidate : candidates) {
      std::error_code ignored;
      if (fs::is_regular_file(candidate, ignored)) return candidate;
      searched.push_back(candidate.lexically_normal().string());
    }
    throw InputError(file.string() + ": include file '" + include + "' (parameter '" + includePath +
                     "') not found; searched: " + joined(searched, ", "));
  }

  // "a.xml -> b.xml -> a.xml"
  std::string cycleText(const fs::path& includedFile) const {
    std::vector<std::string> files;
    for (const auto& file : chain_) files.push_back(file.string());
    files.push_back(fs::weakly_canonical(includedFile).string());
    return joined(files, " -> ");
  }

  const std::vector<std::string>& searchPath_;
  std::vector<fs::path> chain_;
};

// ---------------------------------------------------------------------------------------------------
// Overrides

// An override "A/B/Name=value" split into its names ("A", "B", "Name") and its value text.
struct Assignment {
  std::vector<std::string> names;
  std::string value;
};

Assignment parseAssignment(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) {
    throw InputError("override '" + text + "': expected 'Sublist/Parameter Name=value'");
  }
  Assignment parsed{{}, trimmed(text.substr(equals + 1))};
  const std::string lhs = text.substr(0, equals);
  for (std::size_t start = 0;;) {
    const auto slash = lhs.find('/', start);
    parsed.names.push_back(trimmed(lhs.substr(start, slash == std::string::npos ? slash : slash - start)));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (std::any_of(parsed.names.begin(), parsed.names.end(), [](const auto& name) { return name.empty(); })) {
    throw InputError("override '" + text + "': empty name in parameter path '" + trimmed(lhs) + "'");
  }
  return parsed;
}

// Parses the whole of `text` as a T ("3x" is not an int).
template <class T>
std::optional<T> parseNumber(const std::string& text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::optional<bool> parseBool(const std::string& text) {
  const std::string word = lowercase(text);
  if (word == "true" || word == "1" || word == "yes") return true;
  if (word == "false" || word == "0" || word == "no") return false;
  return std::nullopt;
}

template <class T>
std::optional<any> asAny(const std::optional<T>& value) {
  return value ? std::optional<any>(any(*value)) : std::nullopt;
}

// "{0, -9.81}" or "0, -9.81" (as in the XML file): every entry a number, at least one.
std::optional<Teuchos::Array<double>> parseDoubleArray(const std::string& input) {
  std::string text = trimmed(input);
  if (text.size() >= 2 && text.front() == '{' && text.back() == '}') text = text.substr(1, text.size() - 2);
  Teuchos::Array<double> values;
  for (std::size_t start = 0;;) {
    const auto comma = text.find(',', start);
    const auto number = parseNumber<double>(trimmed(text.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (!number) return std::nullopt;
    values.push_back(*number);
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

// `text` converted to the type `like` holds; empty if it does not convert (or the type is unsupported).
std::optional<any> convertedLike(const any& like, const std::string& text) {
  const std::type_info& type = like.type();
  if (type == typeid(std::string)) return any(text);
  if (type == typeid(int)) return asAny(parseNumber<int>(text));
  if (type == typeid(long long)) return asAny(parseNumber<long long>(text));
  if (type == typeid(double)) return asAny(parseNumber<double>(text));
  if (type == typeid(bool)) return asAny(parseBool(text));
  if (type == typeid(Teuchos::Array<double>)) return asAny(parseDoubleArray(text));
  return std::nullopt;
}

// Below a pass-through sublist nothing may say the type: take the narrowest reading of the text.
any inferredValue(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first != std::string::npos && text[first] == '{')
    if (const auto value = parseDoubleArray(text)) return any(*value);  // {1, 2}: Array(double)
  if (const auto value = parseNumber<int>(text)) return any(*value);
  if (const auto value = parseNumber<double>(text)) return any(*value);
  if (const auto value = parseBool(text)) return any(*value);
  return any(text);
}

// `text` converted to the type of `like`, the entry that decides an override's type.
any convertedValue(const ParameterEntry& like, const std::string& text, const std::string& path,
                   const std::string& context) {
  if (const auto value = convertedLike(like.getAny(false), text)) return *value;
  const bool array = like.getAny(false).type() == typeid(Teuchos::Array<double>);
  throw InputError(context + ": parameter '" + path + "' expects a value of type " + like.getAny(false).typeName() +
                   ", got '" + text + "'" + (array ? " (write it as {0.0, -9.81})" : ""));
}

// The (sub)list an override's parameter lands in, with what `valid` says about that level.
struct OverrideTarget {
  ParameterList* list;
  const ParameterList* valid;  // matching level of `valid`; null below a pass-through one without it
  bool passThrough;            // at or below a pass-through sublist
  std::string path;
};

// Follows (and creates in `list`) the sublists of an override's path, checking them against `valid`.
OverrideTarget descend(ParameterList& list, const ParameterList& valid, const std::vector<std::string>& sublists,
                       const std::string& context) {
  OverrideTarget target{&list, &valid, false, ""};
  for (const auto& name : sublists) {
    const std::string path = joinPath(target.path, name);
    if (!target.passThrough) {
      if (!target.valid->isParameter(name)) {
        throw InputError(context + ": " + unknownNameMessage(name, target.path, *target.valid));
      }
      if (!target.valid->isSublist(name)) throw InputError(context + ": '" + path + "' is a parameter, not a sublist");
      target.passThrough = isPassThrough(*target.valid, name);
      target.valid = &target.valid->sublist(name);
    } else {
      target.valid = target.valid != nullptr && target.valid->isSublist(name) ? &target.valid->sublist(name) : nullptr;
    }
    if (target.list->isParameter(name) && !target.list->isSublist(name)) {
      throw InputError(context + ": '" + path + "' is a parameter in the input, not a sublist");
    }
    target.list = &target.list->sublist(name);
    target.path = path;
  }
  return target;
}

// The entry whose type the override's value takes, or null if the type must be inferred.
const ParameterEntry* typeTemplate(const OverrideTarget& target, const std::string& name, const std::string& context) {
  const std::string path = joinPath(target.path, name);
  if (target.list->isSublist(name) || (!target.passThrough && target.valid->isSublist(name))) {
    throw InputError(context + ": '" + path + "' is a sublist, not a parameter");
  }
  if (!target.passThrough) {
    if (!target.valid->isParameter(name)) {
      throw InputError(context + ": " + unknownNameMessage(name, target.path, *target.valid));
    }
    return target.valid->getEntryPtr(name);
  }
  if (const ParameterEntry* existing = target.list->getEntryPtr(name)) return existing;
  if (target.valid != nullptr && target.valid->isParameter(name) && !target.valid->isSublist(name)) {
    return target.valid->getEntryPtr(name);
  }
  return nullptr;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Public interface

Teuchos::RCP<ParameterList> readParameterFile(const std::string& path, const std::vector<std::string>& searchPath) {
  return IncludeReader(searchPath).read(path);
}

void applyOverride(ParameterList& list, const ParameterList& valid, const std::string& assignment) {
  const Assignment parsed = parseAssignment(assignment);
  const std::string context = "override '" + assignment + "'";
  ParameterList updated(list);  // sublists on the path are created in a copy: a failure changes nothing
  const std::vector<std::string> sublists(parsed.names.begin(), parsed.names.end() - 1);
  const OverrideTarget target = descend(updated, valid, sublists, context);
  const std::string& name = parsed.names.back();

  const ParameterEntry* like = typeTemplate(target, name, context);
  const any value = like != nullptr ? convertedValue(*like, parsed.value, joinPath(target.path, name), context)
                                    : inferredValue(parsed.value);
  ParameterEntry entry;  // no validator: ranges are checked by validateAndFillDefaults, as for the file
  entry.setAnyValue(value);
  target.list->setEntry(name, entry);
  list = updated;
}

void validateAndFillDefaults(ParameterList& list, const ParameterList& valid, const std::string& source) {
  ParameterList result(list.name());
  fillLevel(list, valid, "", source, result);
  list = result;  // only now, so a failed validation leaves `list` as it was
}

void printWithDocs(const ParameterList& list, std::ostream& os, int indent) {
  const std::string margin(static_cast<std::size_t>(std::max(indent, 0)), ' ');
  for (auto it = list.begin(); it != list.end(); ++it) {
    const ParameterEntry& entry = list.entry(it);
    const std::string doc = oneLine(entry.docString());
    const std::string docText = doc.empty() ? "" : "  " + doc;
    if (entry.isList()) {
      os << margin << list.name(it) << ':' << docText << '\n';
      printWithDocs(asList(entry), os, indent + 2);
    } else {
      os << margin << list.name(it) << " = " << formatValue(entry.getAny(false)) << "   [" << typeName(entry) << ']'
         << docText << validatorNote(entry) << '\n';
    }
  }
}

}  // namespace plunge
