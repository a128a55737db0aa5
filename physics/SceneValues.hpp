// Reading vector parameters of a validated scene (their lengths were checked against the dimension).
#pragma once

#include "core/Types.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>

#include <string>

namespace plunge {

// The first Dim entries of the Array(double) parameter `name` of `list`.
template <int Dim>
Vec<Dim> vecOf(const Teuchos::ParameterList& list, const std::string& name) {
  const auto& a = list.get<Teuchos::Array<double>>(name);
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d) v[d] = a[d];
  return v;
}

}  // namespace plunge
