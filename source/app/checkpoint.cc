#include <dualcontact/app/checkpoint.h>
#include <dualcontact/base/input_error.h>
#include <dualcontact/output/files.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  namespace
  {
    const char *stage_name(const SolveStage s)
    {
      return s == SolveStage::normal ? "normal" : s == SolveStage::tangential ? "tangential" : "rolling";
    }

    void write_field(std::ostream &out, const std::string &name, const SurfaceField &f)
    {
      out << name << ' ' << f.n_points() << ' ' << f.n_components() << '\n';
      for (const double v : f.values())
        out << v << '\n';
    }
  } // namespace

  void write_checkpoint(const std::string &path, const Checkpoint &c)
  {
    write_file_atomically(path, [&](std::ostream &out) {
      out << std::setprecision(17) << "dualcontact checkpoint 1\n"
          << "stage " << stage_name(c.stage) << "\nstage_step " << c.stage_step << "\niteration "
          << c.iteration << "\nload_steps " << c.load_steps << "\ndepth " << c.depth
          << "\nstep_size " << c.step_size << "\ncreepage " << c.creepage << '\n';
      write_field(out, "iterate", c.iterate);
      if (c.tangential_target)
        write_field(out, "tangential_target", *c.tangential_target);
      out << "end\n";
    });
  }

  Checkpoint read_checkpoint(const std::string &path)
  {
    std::ifstream in(path);
    if (!in)
      throw InputError(path + ": no checkpoint to resume from (a run writes one every "
                              "Output/Checkpoint interval seconds, and removes it when it "
                              "converges)");
    const auto damaged = [&](const std::string &what) {
      return InputError(path + ": the checkpoint is damaged (" + what + ")");
    };
    std::string line;
    if (!std::getline(in, line) || line != "dualcontact checkpoint 1")
      throw damaged("not a dualcontact checkpoint of this version");
    Checkpoint  c;
    std::string key, stage;
    bool        ended = false;
    while (!ended && in >> key)
      if (key == "stage")
        in >> stage;
      else if (key == "stage_step")
        in >> c.stage_step;
      else if (key == "iteration")
        in >> c.iteration;
      else if (key == "load_steps")
        in >> c.load_steps;
      else if (key == "depth")
        in >> c.depth;
      else if (key == "step_size")
        in >> c.step_size;
      else if (key == "creepage")
        in >> c.creepage;
      else if (key == "iterate" || key == "tangential_target")
        {
          unsigned int points = 0, components = 0;
          in >> points >> components;
          SurfaceField f(points, components);
          for (double &v : f.values())
            in >> v;
          (key == "iterate" ? c.iterate : c.tangential_target.emplace()) = f;
        }
      else if (key == "end")
        ended = true;
      else
        throw damaged("unknown line '" + key + "'");
    if (!in || !ended || c.iterate.n_points() == 0)
      throw damaged("it ends early");
    if (stage == "normal")
      c.stage = SolveStage::normal;
    else if (stage == "tangential")
      c.stage = SolveStage::tangential;
    else if (stage == "rolling")
      c.stage = SolveStage::rolling;
    else
      throw damaged("unknown stage '" + stage + "'");
    return c;
  }
} // namespace dualcontact
