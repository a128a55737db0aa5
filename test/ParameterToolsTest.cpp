// Tests for io/ParameterTools: XML reading with includes, overrides, validation and printing.
#include "io/ParameterTools.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace plunge {
namespace {

namespace fs = std::filesystem;
using Teuchos::ParameterList;
using Teuchos::rcp;

// The valid list the tests validate against: scalars of each type, validators, nested sublists and a
// pass-through sublist with a default.
ParameterList makeValid() {
  ParameterList valid("Scene");
  valid.set("Name", std::string("dam break"), "Scene name used in output files");
  valid.set("Steps", 100, "Number of time steps", rcp(new Teuchos::EnhancedNumberValidator<int>(1, 1000000)));
  valid.set("Output", true, "Write output files");
  valid.set("Particle Count", 1000LL, "Total number of particles");

  ParameterList& time = valid.sublist("Time", false, "Time integration");
  time.set("CFL", 0.25, "Courant number", rcp(new Teuchos::EnhancedNumberValidator<double>(0.0, 1.0)));
  time.set("End Time", 1.0, "Simulated time [s]");

  ParameterList& solver = valid.sublist("Linear Solver", false, "Pressure Poisson solver");
  solver.set("Solver", std::string("CG"), "Krylov method",
             rcp(new Teuchos::StringToIntegralParameterEntryValidator<int>(
                 Teuchos::tuple<std::string>("CG", "GMRES"), "Solver")));
  solver.set("Tolerance", 1e-8, "Relative residual tolerance");
  solver.sublist("Nested").set("Depth", 3, "Nesting depth");
  ParameterList& belos = solver.sublist("Belos", false, "Handed to Belos as is");
  belos.disableRecursiveValidation();
  belos.set("Maximum Iterations", 500, "Belos iteration limit");
  return valid;
}

// Whether `text` contains `part`; the failure message shows both.
::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  const bool found = text.find(part) != std::string::npos;
  return (found ? ::testing::AssertionSuccess() : ::testing::AssertionFailure())
         << "'" << text << "' " << (found ? "contains" : "does not contain") << " '" << part << "'";
}

// The InputError message `action` throws; fails the test if it throws nothing or something else.
template <class Action>
std::string inputErrorOf(Action&& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected InputError, got: " << error.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

std::string validationErrorOf(ParameterList list) {
  return inputErrorOf([&] { validateAndFillDefaults(list, makeValid(), "scene.xml"); });
}

// ---------------------------------------------------------------------------------------------------
// validateAndFillDefaults

TEST(ValidateParameters, UnknownNameListsAllowedNamesAndSuggestsClosest) {
  ParameterList list;
  list.sublist("Time").set("CLF", 0.3);
  EXPECT_EQ(validationErrorOf(list),
            "scene.xml: unknown parameter 'Time/CLF'. Allowed in 'Time': CFL, End Time. Did you mean 'CFL'?");
}

TEST(ValidateParameters, UnknownTopLevelNameSuggestsCaseInsensitiveMatch) {
  ParameterList list;
  list.set("particle count", 5LL);
  EXPECT_EQ(validationErrorOf(list),
            "scene.xml: unknown parameter 'particle count'. Allowed at top level: Linear Solver, Name, Output, "
            "Particle Count, Steps, Time. Did you mean 'Particle Count'?");
}

TEST(ValidateParameters, UnknownNameFarFromAllAllowedHasNoSuggestion) {
  ParameterList list;
  list.set("Gravity", 9.81);
  const std::string message = validationErrorOf(list);
  EXPECT_TRUE(contains(message, "unknown parameter 'Gravity'"));
  EXPECT_FALSE(contains(message, "Did you mean"));
}

TEST(ValidateParameters, WrongTypeNamesPathAndBothTypes) {
  ParameterList list;
  list.sublist("Time").set("End Time", std::string("soon"));
  EXPECT_EQ(validationErrorOf(list), "scene.xml: parameter 'Time/End Time' has type string, expected double");
}

TEST(ValidateParameters, SublistGivenForParameterAndParameterForSublistAreRejected) {
  ParameterList sublistForParameter;
  sublistForParameter.sublist("Steps");
  EXPECT_TRUE(contains(validationErrorOf(sublistForParameter), "'Steps' must be a parameter of type int, but a sublist was given"));

  ParameterList parameterForSublist;
  parameterForSublist.set("Time", 2.0);
  EXPECT_TRUE(contains(validationErrorOf(parameterForSublist), "'Time' must be a sublist"));
}

TEST(ValidateParameters, OutOfRangeDoubleReportsRange) {
  ParameterList list;
  list.sublist("Time").set("CFL", 1.5);
  EXPECT_EQ(validationErrorOf(list), "scene.xml: parameter 'Time/CFL' = 1.5: allowed range is [0, 1]");
}

TEST(ValidateParameters, OutOfRangeIntReportsRange) {
  ParameterList list;
  list.set("Steps", 0);
  EXPECT_EQ(validationErrorOf(list), "scene.xml: parameter 'Steps' = 0: allowed range is [1, 1000000]");
}

TEST(ValidateParameters, BadStringChoiceListsAllowedValues) {
  ParameterList list;
  list.sublist("Linear Solver").set("Solver", std::string("BiCG"));
  EXPECT_EQ(validationErrorOf(list),
            "scene.xml: parameter 'Linear Solver/Solver' = BiCG: allowed values are CG, GMRES");
}

TEST(ValidateParameters, ValidatorWithoutListOrRangeGivesItsOwnTrimmedMessage) {
  // Stands for validators such as FileNameValidator that neither list strings nor give a range.
  struct Rejecting : Teuchos::ParameterEntryValidator {
    const std::string getXMLTypeName() const override { return "Rejecting"; }
    void printDoc(const std::string&, std::ostream&) const override {}
    ValidStringsList validStringValues() const override { return Teuchos::null; }
    void validate(const Teuchos::ParameterEntry& entry, const std::string&, const std::string&) const override {
      // Accepts the default only (Teuchos validates defaults when they are set).
      if (Teuchos::any_cast<std::string>(entry.getAny(false)) != "a") {
        throw Teuchos::Exceptions::InvalidParameterValue("  must name an\n existing file\n");
      }
    }
  };
  ParameterList valid;
  valid.set("Path", std::string("a"), "", rcp(new Rejecting));
  ParameterList list;
  list.set("Path", std::string("nowhere.stl"));
  EXPECT_EQ(inputErrorOf([&] { validateAndFillDefaults(list, valid, "in.xml"); }),
            "in.xml: parameter 'Path' = nowhere.stl: must name an existing file");
}

TEST(ValidateParameters, IntGivenForDoubleIsPromoted) {
  ParameterList list;
  list.sublist("Time").set("End Time", 2);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  ASSERT_TRUE(list.sublist("Time").isType<double>("End Time"));
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("End Time"), 2.0);
}

TEST(ValidateParameters, IntGivenForLongLongIsAWrongType) {
  ParameterList list;
  list.set("Particle Count", 5);
  EXPECT_EQ(validationErrorOf(list), "scene.xml: parameter 'Particle Count' has type int, expected long long");
}

TEST(ValidateParameters, FillsDefaultsIncludingNestedSublists) {
  ParameterList list;
  list.set("Steps", 7);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  EXPECT_EQ(list.get<int>("Steps"), 7);
  EXPECT_EQ(list.get<std::string>("Name"), "dam break");
  EXPECT_EQ(list.get<long long>("Particle Count"), 1000LL);
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("CFL"), 0.25);
  EXPECT_EQ(list.sublist("Linear Solver").sublist("Nested").get<int>("Depth"), 3);
  EXPECT_EQ(list.sublist("Linear Solver").sublist("Belos").get<int>("Maximum Iterations"), 500);
  EXPECT_EQ(list.getEntry("Steps").docString(), "Number of time steps");
  EXPECT_FALSE(list.getEntry("Steps").validator().is_null());
}

TEST(ValidateParameters, PrintWithDocsShowsValuesTypesDocsAndValidators) {
  ParameterList list;
  list.sublist("Time").set("End Time", 2.5);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  std::ostringstream os;
  printWithDocs(list, os);
  const std::string text = os.str();
  EXPECT_TRUE(contains(text, "Name = dam break   [string]  Scene name used in output files\n"));
  EXPECT_TRUE(contains(text, "Steps = 100   [int]  Number of time steps   (range [1, 1000000])\n"));
  EXPECT_TRUE(contains(text, "Output = true   [bool]  Write output files\n"));
  EXPECT_TRUE(contains(text, "\nTime:  Time integration\n  CFL = 0.25   [double]  Courant number   (range [0, 1])\n"
                              "  End Time = 2.5   [double]  Simulated time [s]\n"));
  EXPECT_TRUE(contains(text, "  Solver = CG   [string]  Krylov method   (allowed: CG, GMRES)\n"));
  EXPECT_TRUE(contains(text, "  Tolerance = 1e-08   [double]  Relative residual tolerance\n"));
  EXPECT_TRUE(contains(text, "\n  Nested:\n    Depth = 3   [int]  Nesting depth\n"));
  EXPECT_TRUE(contains(text, "\n  Belos:  Handed to Belos as is\n    Maximum Iterations = 500   [int]"));
}

TEST(ValidateParameters, PrintWithDocsHonoursIndent) {
  ParameterList list;
  list.set("Answer", 42, "The answer");
  std::ostringstream os;
  printWithDocs(list, os, 4);
  EXPECT_EQ(os.str(), "    Answer = 42   [int]  The answer\n");
}

TEST(ValidateParameters, PassThroughSublistKeepsUnknownKeysAndGetsMissingDefaults) {
  ParameterList list;
  ParameterList& belos = list.sublist("Linear Solver").sublist("Belos");
  belos.set("Convergence Tolerance", 1e-10);
  belos.sublist("Deep").set("Whatever", std::string("kept"));
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  const ParameterList& result = list.sublist("Linear Solver").sublist("Belos");
  EXPECT_DOUBLE_EQ(result.get<double>("Convergence Tolerance"), 1e-10);
  EXPECT_EQ(result.sublist("Deep").get<std::string>("Whatever"), "kept");
  EXPECT_EQ(result.get<int>("Maximum Iterations"), 500);
}

TEST(ValidateParameters, PassThroughSublistKeepsUserValueOverDefault) {
  ParameterList list;
  list.sublist("Linear Solver").sublist("Belos").set("Maximum Iterations", 50);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  EXPECT_EQ(list.sublist("Linear Solver").sublist("Belos").get<int>("Maximum Iterations"), 50);
}

TEST(ValidateParameters, ListIsUnchangedAfterFailedValidation) {
  ParameterList list("Scene");
  list.set("Steps", 7);
  list.sublist("Time").set("End Time", 2);  // would be promoted if validation succeeded
  list.sublist("Linear Solver").set("Solver", std::string("BiCG"));
  const ParameterList before(list);
  EXPECT_FALSE(validationErrorOf(list).empty());
  // validationErrorOf took a copy; validate the original itself too.
  EXPECT_THROW(validateAndFillDefaults(list, makeValid(), "scene.xml"), InputError);
  EXPECT_EQ(list, before);
  EXPECT_TRUE(list.sublist("Time").isType<int>("End Time"));
  EXPECT_FALSE(list.isParameter("Name"));
}

TEST(ValidateParameters, ValidatingTwiceIsStable) {
  ParameterList list;
  list.set("Steps", 9);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  const ParameterList once(list);
  validateAndFillDefaults(list, makeValid(), "scene.xml");
  EXPECT_TRUE(Teuchos::haveSameValues(list, once));
}

// ---------------------------------------------------------------------------------------------------
// readParameterFile

// A fresh directory per test, removed afterwards.
class ParameterFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("plunge-params-" + std::to_string(::getpid())) / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_.parent_path()); }

  // Writes `body` wrapped in a root ParameterList to `relative` under the test directory.
  fs::path write(const std::string& relative, const std::string& body) const {
    return writeRaw(relative, "<ParameterList name=\"root\">\n" + body + "\n</ParameterList>\n");
  }
  fs::path writeRaw(const std::string& relative, const std::string& text) const {
    const fs::path file = dir_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file;
  }

  fs::path dir_;
};

std::string includeOf(const std::string& file) {
  return "<Parameter name=\"Include\" type=\"string\" value=\"" + file + "\"/>";
}

TEST_F(ParameterFileTest, ReadsPlainFile) {
  const auto file = write("scene.xml",
                          "<Parameter name=\"Steps\" type=\"int\" value=\"12\"/>"
                          "<ParameterList name=\"Time\"><Parameter name=\"CFL\" type=\"double\" value=\"0.5\"/>"
                          "</ParameterList>");
  const auto list = readParameterFile(file.string());
  EXPECT_EQ(list->get<int>("Steps"), 12);
  EXPECT_DOUBLE_EQ(list->sublist("Time").get<double>("CFL"), 0.5);
}

TEST_F(ParameterFileTest, IncludeIsResolvedRelativeToIncludingFileAndNests) {
  // The current directory is not dir_, so only resolution against the file's directory can work.
  const auto main = write("scenes/main.xml", "<ParameterList name=\"Linear Solver\">" +
                                                 includeOf("parts/solver.xml") + "</ParameterList>");
  write("scenes/parts/solver.xml", "<Parameter name=\"Solver\" type=\"string\" value=\"GMRES\"/>" +
                                       includeOf("tolerance.xml"));
  write("scenes/parts/tolerance.xml", "<Parameter name=\"Tolerance\" type=\"double\" value=\"1e-6\"/>");
  const auto list = readParameterFile(main.string());
  const ParameterList& solver = list->sublist("Linear Solver");
  EXPECT_EQ(solver.get<std::string>("Solver"), "GMRES");
  EXPECT_DOUBLE_EQ(solver.get<double>("Tolerance"), 1e-6);
  EXPECT_FALSE(solver.isParameter("Include"));
}

TEST_F(ParameterFileTest, IncludeIsFoundViaSearchPathInOrder) {
  const auto main = write("scenes/main.xml", includeOf("shared.xml"));
  write("lib1/shared.xml", "<Parameter name=\"Steps\" type=\"int\" value=\"1\"/>");
  write("lib2/shared.xml", "<Parameter name=\"Steps\" type=\"int\" value=\"2\"/>");
  const auto empty = dir_ / "empty";
  fs::create_directories(empty);
  const auto list = readParameterFile(main.string(), {empty.string(), (dir_ / "lib1").string(),
                                                      (dir_ / "lib2").string()});
  EXPECT_EQ(list->get<int>("Steps"), 1);
  EXPECT_FALSE(list->isParameter("Include"));
}

TEST_F(ParameterFileTest, IncludeNextToFileWinsOverSearchPath) {
  const auto main = write("scenes/main.xml", includeOf("shared.xml"));
  write("scenes/shared.xml", "<Parameter name=\"Steps\" type=\"int\" value=\"3\"/>");
  write("lib/shared.xml", "<Parameter name=\"Steps\" type=\"int\" value=\"4\"/>");
  const auto list = readParameterFile(main.string(), {(dir_ / "lib").string()});
  EXPECT_EQ(list->get<int>("Steps"), 3);
}

TEST_F(ParameterFileTest, ExplicitEntriesWinOverIncludedOnesRecursively) {
  const auto main = write("main.xml", includeOf("base.xml") +
                                          "<Parameter name=\"Steps\" type=\"int\" value=\"20\"/>"
                                          "<ParameterList name=\"Time\">"
                                          "<Parameter name=\"CFL\" type=\"double\" value=\"0.1\"/>"
                                          "</ParameterList>");
  write("base.xml",
        "<Parameter name=\"Steps\" type=\"int\" value=\"10\"/>"
        "<Parameter name=\"Name\" type=\"string\" value=\"base\"/>"
        "<ParameterList name=\"Time\">"
        "<Parameter name=\"CFL\" type=\"double\" value=\"0.9\"/>"
        "<Parameter name=\"End Time\" type=\"double\" value=\"3\"/>"
        "</ParameterList>");
  const auto list = readParameterFile(main.string());
  EXPECT_EQ(list->get<int>("Steps"), 20);
  EXPECT_EQ(list->get<std::string>("Name"), "base");
  EXPECT_DOUBLE_EQ(list->sublist("Time").get<double>("CFL"), 0.1);
  EXPECT_DOUBLE_EQ(list->sublist("Time").get<double>("End Time"), 3.0);
  EXPECT_FALSE(list->isParameter("Include"));
}

TEST_F(ParameterFileTest, IncludeCycleIsDetected) {
  const auto a = write("a.xml", includeOf("b.xml"));
  write("b.xml", "<ParameterList name=\"Linear Solver\">" + includeOf("a.xml") + "</ParameterList>");
  const std::string message = inputErrorOf([&] { readParameterFile(a.string()); });
  EXPECT_TRUE(contains(message, (dir_ / "b.xml").string() + ": parameter 'Linear Solver/Include' = 'a.xml'"));
  EXPECT_TRUE(contains(message, "include cycle"));
  EXPECT_TRUE(contains(message, "a.xml -> " + fs::weakly_canonical(dir_ / "b.xml").string() + " -> "));
}

TEST_F(ParameterFileTest, SelfIncludeIsACycle) {
  const auto a = write("a.xml", includeOf("a.xml"));
  EXPECT_TRUE(contains(inputErrorOf([&] { readParameterFile(a.string()); }), "include cycle"));
}

TEST_F(ParameterFileTest, SameFileIncludedTwiceWithoutCycleIsFine) {
  const auto main = write("main.xml", "<ParameterList name=\"A\">" + includeOf("common.xml") +
                                          "</ParameterList><ParameterList name=\"B\">" + includeOf("common.xml") +
                                          "</ParameterList>");
  write("common.xml", "<Parameter name=\"X\" type=\"int\" value=\"5\"/>");
  const auto list = readParameterFile(main.string());
  EXPECT_EQ(list->sublist("A").get<int>("X"), 5);
  EXPECT_EQ(list->sublist("B").get<int>("X"), 5);
}

TEST_F(ParameterFileTest, MissingIncludeNamesEveryPlaceSearched) {
  const auto main = write("scenes/main.xml",
                          "<ParameterList name=\"Linear Solver\">" + includeOf("solver.xml") + "</ParameterList>");
  const auto sp1 = dir_ / "sp1";
  const auto sp2 = dir_ / "sp2";
  const std::string message = inputErrorOf([&] { readParameterFile(main.string(), {sp1.string(), sp2.string()}); });
  EXPECT_EQ(message, main.string() + ": include file 'solver.xml' (parameter 'Linear Solver/Include') not found; "
                                     "searched: " +
                         (dir_ / "scenes/solver.xml").string() + ", " + (sp1 / "solver.xml").string() + ", " +
                         (sp2 / "solver.xml").string());
}

TEST_F(ParameterFileTest, MalformedXmlNamesFileAndParseError) {
  const auto file = writeRaw("bad.xml", "<ParameterList><Parameter name=\"a\" type=\"int\" value=\"1\">"
                                        "</ParameterList>");
  const std::string message = inputErrorOf([&] { readParameterFile(file.string()); });
  EXPECT_TRUE(contains(message, file.string() + ": cannot read parameter file: XML parse error at line 1"));
  EXPECT_FALSE(contains(message, "Throw number"));
}

TEST_F(ParameterFileTest, MalformedIncludedFileIsNamed) {
  const auto main = write("main.xml", includeOf("broken.xml"));
  const auto broken = writeRaw("broken.xml", "not xml at all");
  EXPECT_TRUE(contains(inputErrorOf([&] { readParameterFile(main.string()); }),
              broken.string() + ": cannot read parameter file"));
}

TEST_F(ParameterFileTest, MissingFileIsNamed) {
  const auto file = dir_ / "absent.xml";
  EXPECT_EQ(inputErrorOf([&] { readParameterFile(file.string()); }), file.string() + ": parameter file not found");
}

// ---------------------------------------------------------------------------------------------------
// applyOverride

TEST(ApplyOverride, SetsIntDoubleBoolStringAndLongLong) {
  const ParameterList valid = makeValid();
  ParameterList list;
  applyOverride(list, valid, "Steps=250");
  applyOverride(list, valid, "Time/CFL=0.5");
  applyOverride(list, valid, "Output=No");
  applyOverride(list, valid, "Linear Solver/Solver=GMRES");
  applyOverride(list, valid, "Particle Count=123456789012");
  EXPECT_EQ(list.get<int>("Steps"), 250);
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("CFL"), 0.5);
  EXPECT_EQ(list.get<bool>("Output"), false);
  EXPECT_EQ(list.sublist("Linear Solver").get<std::string>("Solver"), "GMRES");
  EXPECT_EQ(list.get<long long>("Particle Count"), 123456789012LL);
  validateAndFillDefaults(list, valid, "command line");
  EXPECT_EQ(list.get<int>("Steps"), 250);
}

TEST(ApplyOverride, SetsArrayOfDoubleWithOrWithoutBraces) {
  ParameterList valid;
  Teuchos::Array<double> g;
  g.push_back(0.0);
  g.push_back(-9.81);
  valid.set("Gravity", g, "Body force");
  ParameterList list;
  const auto values = [&] { return list.get<Teuchos::Array<double>>("Gravity").toVector(); };
  applyOverride(list, valid, "Gravity={1.5, -2}");
  EXPECT_EQ(values(), (std::vector<double>{1.5, -2.0}));
  applyOverride(list, valid, "Gravity= 0.25 ,3e-1,-4 ");
  EXPECT_EQ(values(), (std::vector<double>{0.25, 0.3, -4.0}));
  for (const std::string bad : {"{}", "{1, x}", "1,,2", ""})
    EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Gravity=" + bad); }),
                         "expects a value of type Array(double), got '" + bad + "' (write it as {0.0, -9.81})"))
        << bad;
}

TEST(ApplyOverride, IntegerTextForDoubleBecomesDouble) {
  ParameterList list;
  applyOverride(list, makeValid(), "Time/End Time=3");
  ASSERT_TRUE(list.sublist("Time").isType<double>("End Time"));
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("End Time"), 3.0);
}

TEST(ApplyOverride, SplitsAtFirstEqualsAndIgnoresSurroundingBlanks) {
  ParameterList list;
  applyOverride(list, makeValid(), " Linear Solver / Tolerance = 1e-10 ");
  applyOverride(list, makeValid(), "Name=a=b");
  EXPECT_DOUBLE_EQ(list.sublist("Linear Solver").get<double>("Tolerance"), 1e-10);
  EXPECT_EQ(list.get<std::string>("Name"), "a=b");
}

TEST(ApplyOverride, BoolAcceptsCommonSpellings) {
  const ParameterList valid = makeValid();
  for (const std::string text : {"true", "TRUE", "1", "yes", "Yes"}) {
    ParameterList list;
    applyOverride(list, valid, "Output=" + text);
    EXPECT_TRUE(list.get<bool>("Output")) << text;
  }
  for (const std::string text : {"false", "False", "0", "no", "NO"}) {
    ParameterList list;
    list.set("Output", true);
    applyOverride(list, valid, "Output=" + text);
    EXPECT_FALSE(list.get<bool>("Output")) << text;
  }
}

TEST(ApplyOverride, ReplacesExistingValueAndKeepsOtherEntries) {
  ParameterList list;
  list.sublist("Time").set("CFL", 0.2);
  list.sublist("Time").set("End Time", 4.0);
  applyOverride(list, makeValid(), "Time/CFL=0.3");
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("CFL"), 0.3);
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("End Time"), 4.0);
}

TEST(ApplyOverride, IntoPassThroughSublistInfersOrKeepsType) {
  const ParameterList valid = makeValid();
  ParameterList list;
  list.sublist("Linear Solver").sublist("Belos").set("Convergence Tolerance", 1e-8);
  applyOverride(list, valid, "Linear Solver/Belos/Convergence Tolerance=1");  // type from the list: double
  applyOverride(list, valid, "Linear Solver/Belos/Verbosity=33");             // inferred: int
  applyOverride(list, valid, "Linear Solver/Belos/Block Size=2.5");           // inferred: double
  applyOverride(list, valid, "Linear Solver/Belos/Implicit=yes");             // inferred: bool
  applyOverride(list, valid, "Linear Solver/Belos/Orthogonalization=ICGS");   // inferred: string
  applyOverride(list, valid, "Linear Solver/Belos/Deep/Level=4");             // sublists below are free
  applyOverride(list, valid, "Linear Solver/Belos/Maximum Iterations=1");     // type from valid's default
  applyOverride(list, valid, "Linear Solver/Belos/Shift={200, -1.5}");        // inferred: Array(double)
  const ParameterList& belos = list.sublist("Linear Solver").sublist("Belos");
  ASSERT_TRUE(belos.isType<Teuchos::Array<double>>("Shift"));
  EXPECT_EQ(belos.get<Teuchos::Array<double>>("Shift").size(), 2);
  EXPECT_DOUBLE_EQ(belos.get<Teuchos::Array<double>>("Shift")[1], -1.5);
  ASSERT_TRUE(belos.isType<double>("Convergence Tolerance"));
  EXPECT_DOUBLE_EQ(belos.get<double>("Convergence Tolerance"), 1.0);
  EXPECT_EQ(belos.get<int>("Verbosity"), 33);
  EXPECT_DOUBLE_EQ(belos.get<double>("Block Size"), 2.5);
  EXPECT_TRUE(belos.get<bool>("Implicit"));
  EXPECT_EQ(belos.get<std::string>("Orthogonalization"), "ICGS");
  EXPECT_EQ(belos.sublist("Deep").get<int>("Level"), 4);
  EXPECT_EQ(belos.get<int>("Maximum Iterations"), 1);
  validateAndFillDefaults(list, valid, "command line");
  EXPECT_EQ(list.sublist("Linear Solver").sublist("Belos").get<int>("Verbosity"), 33);
}

TEST(ApplyOverride, UnknownPathListsAllowedNamesWhereItFailed) {
  const ParameterList valid = makeValid();
  ParameterList list;
  EXPECT_EQ(inputErrorOf([&] { applyOverride(list, valid, "Time/Cfl=0.3"); }),
            "override 'Time/Cfl=0.3': unknown parameter 'Time/Cfl'. Allowed in 'Time': CFL, End Time. "
            "Did you mean 'CFL'?");
  EXPECT_EQ(inputErrorOf([&] { applyOverride(list, valid, "Tme/CFL=0.3"); }),
            "override 'Tme/CFL=0.3': unknown parameter 'Tme'. Allowed at top level: Linear Solver, Name, Output, "
            "Particle Count, Steps, Time. Did you mean 'Time'?");
  EXPECT_EQ(list.numParams(), 0);
}

TEST(ApplyOverride, SublistAndParameterConfusionIsRejected) {
  const ParameterList valid = makeValid();
  ParameterList list;
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Steps/X=1"); }),
              "'Steps' is a parameter, not a sublist"));
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Time=1"); }),
              "'Time' is a sublist, not a parameter"));
}

TEST(ApplyOverride, UnconvertibleValueNamesOverridePathAndType) {
  const ParameterList valid = makeValid();
  ParameterList list;
  EXPECT_EQ(inputErrorOf([&] { applyOverride(list, valid, "Steps=3x"); }),
            "override 'Steps=3x': parameter 'Steps' expects a value of type int, got '3x'");
  EXPECT_EQ(inputErrorOf([&] { applyOverride(list, valid, "Time/CFL=fast"); }),
            "override 'Time/CFL=fast': parameter 'Time/CFL' expects a value of type double, got 'fast'");
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Output=maybe"); }), "type bool"));
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Steps=99999999999"); }), "type int"));
  EXPECT_EQ(list.numParams(), 0);  // not even the "Time" sublist was created
}

TEST(ApplyOverride, MalformedAssignmentIsRejected) {
  const ParameterList valid = makeValid();
  ParameterList list;
  EXPECT_EQ(inputErrorOf([&] { applyOverride(list, valid, "Steps"); }),
            "override 'Steps': expected 'Sublist/Parameter Name=value'");
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "=3"); }), "empty name"));
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Time//CFL=1"); }), "empty name"));
  EXPECT_TRUE(contains(inputErrorOf([&] { applyOverride(list, valid, "Time/=1"); }), "empty name"));
}

TEST(ApplyOverride, ValueIsRangeCheckedOnlyByValidation) {
  const ParameterList valid = makeValid();
  ParameterList list;
  applyOverride(list, valid, "Time/CFL=5");
  EXPECT_DOUBLE_EQ(list.sublist("Time").get<double>("CFL"), 5.0);
  EXPECT_EQ(inputErrorOf([&] { validateAndFillDefaults(list, valid, "command line"); }),
            "command line: parameter 'Time/CFL' = 5: allowed range is [0, 1]");
}

TEST(ApplyOverride, OverridesAlreadyValidatedList) {
  // A validated entry carries its validator; the override must replace it without range-checking.
  const ParameterList valid = makeValid();
  ParameterList list;
  validateAndFillDefaults(list, valid, "scene.xml");
  applyOverride(list, valid, "Steps=0");
  EXPECT_EQ(list.get<int>("Steps"), 0);
  EXPECT_THROW(validateAndFillDefaults(list, valid, "command line"), InputError);
}

}  // namespace
}  // namespace plunge
