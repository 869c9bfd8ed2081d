#ifndef ONTOLOGICAL_PLANNER_PROLOG_ENGINE_H
#define ONTOLOGICAL_PLANNER_PROLOG_ENGINE_H

#include <SWI-Prolog.h>

#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace ontological_planner::core
{
/** \brief A value read back from a Prolog answer: text (atom/string) or number. */
using PrologValue = std::variant<std::string, double>;

/** \brief An argument of a call: an atom or a (UTF-8) string passed in, or an unbound variable. */
struct PrologArg
{
  enum class Kind
  {
    Var,
    Atom,
    String
  };
  Kind kind{Kind::Var};
  std::string text;
  static PrologArg atom(const std::string& value) { return {Kind::Atom, value}; }
  /** \brief An atom, or an unbound variable when value is empty (a typed service's "any"). */
  static PrologArg atomOrVar(const std::string& value) { return {value.empty() ? Kind::Var : Kind::Atom, value}; }
  static PrologArg string(const std::string& value) { return {Kind::String, value}; }
  static PrologArg var() { return {Kind::Var, {}}; }
};

/**
 * \brief The embedded SWI-Prolog system of this process (one per process).
 *
 * Calls may come from any thread; each thread gets its own Prolog engine on first use.
 * Errors raised by Prolog become ReasonerError with the Prolog message text.
 */
class PrologEngine
{
public:
  /** \brief Initialises SWI-Prolog once for this process (later calls reuse it). */
  static PrologEngine& instance();

  /** \brief Loads a Prolog module file (use_module/1). */
  void loadModule(const std::string& file);

  /** \brief Calls Module:Predicate(Args...) and returns every solution's arguments. */
  std::vector<std::vector<PrologValue>> solutions(const std::string& module, const std::string& predicate,
                                                  const std::vector<PrologArg>& args);

  /** \brief Calls Module:Predicate/arity once with arguments built by build_args; throws if it fails or raises. */
  void callOnce(const std::string& module, const std::string& predicate, int arity,
                const std::function<void(term_t)>& build_args);

  /**
   * \brief Calls Module:Predicate/arity once with arguments built by build_args: false when it fails, else true with,
   * in answer, the values the call gave the arguments build_args left unbound (the others are empty); throws if it
   * raises.
   */
  bool tryCall(const std::string& module, const std::string& predicate, int arity,
               const std::function<void(term_t)>& build_args, std::vector<PrologValue>& answer);

  /**
   * \brief Stops the client query computing now and every one started later (query_server:qs_stop/0): they
   * fail with "the reasoner is shutting down". Meant for another thread than the one running the query
   * (a signal thread): that thread gets a Prolog engine for the call and gives it back.
   */
  void stopQueries();

private:
  PrologEngine();
};

}  // namespace ontological_planner::core

#endif
