#include <dualcontact/parameters/scene.h>

namespace dualcontact
{
  void SceneParameters::declare(ParameterHandler &prm)
  {
    BodyParameters::declare(prm);
    MaterialParameters::declare(prm);
    StampParameters::declare(prm);
    LoadingParameters::declare(prm);
    ContactParameters::declare(prm);
    SolverParameters::declare(prm);
    OutputParameters::declare(prm);
  }

  void SceneParameters::parse(ParameterHandler &prm, const EntryLocator &locate)
  {
    material.parse(prm, locate);
    body.parse(prm, locate);
    stamp.parse(prm, locate);
    loading.parse(prm, locate);
    contact.parse(prm);
    solver.parse(prm, locate);
    output.parse(prm);

    if (body.engine == Engine::finite_element)
      // Q1/Q2 displacement elements lock as nu -> 0.5 (doc/theory.md).
      require(material.poisson_ratio < 0.5, locate, "Material/Poisson ratio",
              "must be < 0.5 for a finite-element body (incompressible "
              "material needs a mixed formulation)");
  }
} // namespace dualcontact
