#include <dualcontact/engine/fem/body_shape.h>
#include <dualcontact/engine/parameters.h>

namespace dualcontact
{
  void BodyParameters::declare(dealii::ParameterHandler &prm)
  {
    const auto &shapes = body_shape_registry();
    prm.enter_subsection("Body");
    prm.declare_entry("Model", "half-space",
                      dealii::Patterns::Selection("half-space|" + shapes.selection()),
                      "The elastic body. half-space: x3 > 0 with its known "
                      "Green's function (Boussinesq-Cerruti) on a square grid. "
                      "The others are meshed with finite elements: " +
                        shapes.documentation() + ".");
    HalfSpaceParameters::declare(prm);
    FiniteElementParameters::declare(prm);
    prm.leave_subsection();
  }

  void BodyParameters::parse(dealii::ParameterHandler &prm, const EntryLocator &locate)
  {
    prm.enter_subsection("Body");
    model  = prm.get("Model");
    engine = model == "half-space" ? Engine::half_space : Engine::finite_element;
    half_space.parse(prm, locate);
    if (engine == Engine::finite_element)
      fe.parse(prm, model, locate);
    prm.leave_subsection();
  }
} // namespace dualcontact
