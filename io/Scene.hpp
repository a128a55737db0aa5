// A scene: the validated Teuchos ParameterList read from one XML file (with includes and
// command-line overrides). The valid list below is the input reference `plunge check` prints.
#pragma once

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace plunge {

// Directory of the installed reusable sublists (parameter-lists/), searched for includes.
std::string parameterListsDirectory();

// The complete valid scene: every sublist with defaults, doc strings and validators.
Teuchos::RCP<const Teuchos::ParameterList> sceneValidParameters();
// The valid list of one entry of "Geometry/Blocks" (a fluid block, wall box, ...) in 2D or 3D.
Teuchos::RCP<const Teuchos::ParameterList> blockValidParameters(int dim);

struct SceneInput {
  std::string path;
  Teuchos::RCP<Teuchos::ParameterList> params;  // validated, defaults filled in
  int dimension = 2;
};

// The particle fields a snapshot can hold, and "position, velocity" split into names.
std::vector<std::string> snapshotFieldNames();
std::vector<std::string> splitFieldList(const std::string& list);

// Reads `path`, applies the "--set" overrides in order, validates everything (including the
// Belos/Ifpack2 names and vector lengths against the dimension). Throws InputError naming the
// file, the parameter path and what is allowed.
SceneInput loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

// Validates a file holding one reusable sublist (e.g. a "Linear Solver" preset): its root list's
// name must be a top-level sublist of the scene. Returns the validated list.
Teuchos::RCP<Teuchos::ParameterList> loadSublistFile(const std::string& path,
                                                     const std::vector<std::string>& overrides = {});

}  // namespace plunge
