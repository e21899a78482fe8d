#pragma once

/**
 * @file
 * @brief Plugins by name. A stamp, a contact law, an iteration scheme or a
 * body shape is one class in one file with a registration function; the
 * folder's register list calls it. The parameter file's Selection and its
 * documentation are made from the registry, so a new plugin needs no edit
 * anywhere else.
 *
 * The library is static: objects that register themselves from their own
 * file would be dropped by the linker when nothing else refers to them, so
 * registration is an explicit call.
 */

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dualcontact
{
  /** @brief What a plugin of kind @p Product says about itself, as data (none by default). */
  template <typename Product>
  struct PluginTraits
  {
    struct type
    {};
  };

  /**
   * @brief Named factories of @p Product, made from @p Args, each with the
   * plugin's traits (PluginTraits<Product>::type), which can be asked for
   * without making the plugin.
   */
  template <typename Product, typename... Args>
  class Registry
  {
  public:
    using Factory = std::function<std::unique_ptr<Product>(Args...)>;

    struct Entry
    {
      std::string name;
      std::string description;
      Factory     create;
      /** The plugin's own entries, declared where the registry's user says (may be empty). */
      std::function<void(dealii::ParameterHandler &)> declare_parameters;
    };

    using Traits = typename PluginTraits<Product>::type;

    void add(Entry entry, Traits traits = {})
    {
      entries.push_back(std::move(entry));
      traits_of.push_back(traits);
    }

    /** @brief The traits @p name was registered with. */
    const Traits &traits(const std::string &name) const
    {
      for (unsigned int i = 0; i < entries.size(); ++i)
        if (entries[i].name == name)
          return traits_of[i];
      throw std::logic_error("no plugin named '" + name + "' (selection: " + selection() + ")");
    }

    /** @brief "a|b|c", for Patterns::Selection. */
    std::string selection() const
    {
      std::string s;
      for (const auto &e : entries)
        s += (s.empty() ? "" : "|") + e.name;
      return s;
    }

    /** @brief "a: what a is; b: ...", for the entry's documentation. */
    std::string documentation() const
    {
      std::string s;
      for (const auto &e : entries)
        s += (s.empty() ? "" : "; ") + e.name + ": " + e.description;
      return s;
    }

    std::unique_ptr<Product> create(const std::string &name, Args... args) const
    {
      const Entry *e = find(name);
      if (!e)
        throw std::logic_error("no plugin named '" + name + "' (selection: " + selection() + ")");
      return e->create(std::forward<Args>(args)...);
    }

    /** @brief Every plugin's own parameters. */
    void declare_parameters(dealii::ParameterHandler &prm) const
    {
      for (const auto &e : entries)
        if (e.declare_parameters)
          e.declare_parameters(prm);
    }

  private:
    std::vector<Entry>  entries;
    std::vector<Traits> traits_of;

    const Entry *find(const std::string &name) const
    {
      for (const auto &e : entries)
        if (e.name == name)
          return &e;
      return nullptr;
    }
  };
} // namespace dualcontact

/**
 * @brief Defines `const Type &accessor()`, the registry holding every plugin
 * of a folder. @p LIST is a list macro `LIST(X, arg)` with one line
 * `X(name, arg)` per plugin, each naming a function `void register_name(Type &)`
 * defined in that plugin's own file: adding a plugin adds one such line.
 */
#define DUALCONTACT_DEFINE_REGISTRY(Type, accessor, LIST) \
  LIST(DUALCONTACT_DECLARE_REGISTRATION, Type)            \
  const Type &accessor()                                 \
  {                                                      \
    static const Type registry = [] {                    \
      Type r;                                            \
      LIST(DUALCONTACT_CALL_REGISTRATION, r)             \
      return r;                                          \
    }();                                                 \
    return registry;                                     \
  }
#define DUALCONTACT_DECLARE_REGISTRATION(name, Type) void register_##name(Type &);
#define DUALCONTACT_CALL_REGISTRATION(name, r) register_##name(r);
