#include "ontological_planner/prolog_engine.h"

#include "ontological_planner/reasoner.h"

#include <mutex>

namespace ontological_planner::core
{
namespace
{
/** Makes sure the calling thread has a Prolog engine. */
void attachThread()
{
  if (PL_thread_self() == -1 && PL_thread_attach_engine(nullptr) < 0)
    throw ReasonerError("cannot attach a Prolog engine to this thread");
}

/**
 * Frees, when it goes out of scope, the text buffers that PL_get_*chars(BUF_STACK) allocate meanwhile.
 * Inside a foreign predicate Prolog does this on return; for calls from C++ nothing else does, and every
 * converted answer would stay allocated.
 */
class StringBufferScope
{
public:
  StringBufferScope() { PL_mark_string_buffers(&mark_); }
  ~StringBufferScope() { PL_release_string_buffers_from_mark(mark_); }
  StringBufferScope(const StringBufferScope&) = delete;
  StringBufferScope& operator=(const StringBufferScope&) = delete;

private:
  buf_mark_t mark_{};
};

/** Text of a Prolog exception term, as SWI-Prolog would print it. */
std::string exceptionText(term_t exception)
{
  const StringBufferScope buffers;
  fid_t frame = PL_open_foreign_frame();
  term_t args = PL_new_term_refs(2);
  std::string text = "unprintable Prolog exception";
  predicate_t message = PL_predicate("qs_message", 2, "query_server");
  char* chars = nullptr;
  if (PL_put_term(args, exception) && PL_call_predicate(nullptr, PL_Q_CATCH_EXCEPTION, message, args) &&
      PL_get_chars(args + 1, &chars, CVT_ALL | CVT_WRITEQ | REP_UTF8 | BUF_STACK))
    text = chars;
  else if (PL_get_chars(exception, &chars, CVT_WRITEQ | REP_UTF8 | BUF_STACK))
    text = chars;
  PL_discard_foreign_frame(frame);
  return text;
}

void putArg(term_t t, const PrologArg& arg)
{
  switch (arg.kind)
  {
    case PrologArg::Kind::Atom:
    case PrologArg::Kind::String:
      if (!PL_put_chars(t, (arg.kind == PrologArg::Kind::Atom ? PL_ATOM : PL_STRING) | REP_UTF8, arg.text.size(),
                        arg.text.c_str()))
        throw ReasonerError("cannot pass '" + arg.text.substr(0, 80) + "' to Prolog (not valid UTF-8?)");
      break;
    case PrologArg::Kind::Var:
      PL_put_variable(t);
      break;
  }
}

PrologValue readValue(term_t t)
{
  double number = 0.0;
  if (PL_is_number(t) && PL_get_float(t, &number))
    return number;
  char* chars = nullptr;
  size_t length = 0;
  if (PL_get_nchars(t, &length, &chars, CVT_ATOM | CVT_STRING | REP_UTF8 | BUF_STACK))
    return std::string(chars, length);
  if (PL_get_nchars(t, &length, &chars, CVT_WRITEQ | REP_UTF8 | BUF_STACK))
    return std::string(chars, length);
  return std::string();
}

predicate_t lookup(const std::string& module, const std::string& predicate, int arity)
{
  return PL_predicate(predicate.c_str(), arity, module.c_str());
}
}  // namespace

PrologEngine::PrologEngine()
{
  static const char* argv[] = {"ontological_planner", "-q", "--no-packs", "--signals=true", nullptr};
  if (!PL_is_initialised(nullptr, nullptr) && !PL_initialise(4, const_cast<char**>(argv)))
    throw ReasonerError("cannot initialise SWI-Prolog");
}

void PrologEngine::stopQueries()
{
  const bool attached_here = PL_thread_self() == -1;
  callOnce("query_server", "qs_stop", 0, [](term_t) {});
  if (attached_here)
    PL_thread_destroy_engine();
}

PrologEngine& PrologEngine::instance()
{
  static PrologEngine engine;
  return engine;
}

void PrologEngine::loadModule(const std::string& file)
{
  callOnce("system", "use_module", 1, [&](term_t args) {
    if (!PL_put_chars(args, PL_ATOM | REP_UTF8, file.size(), file.c_str()))
      throw ReasonerError("cannot pass the file name '" + file + "' to Prolog");
  });
}

void PrologEngine::callOnce(const std::string& module, const std::string& predicate, int arity,
                            const std::function<void(term_t)>& build_args)
{
  std::vector<PrologValue> answer;
  if (!tryCall(module, predicate, arity, build_args, answer))
    throw ReasonerError(module + ":" + predicate + " failed");
}

bool PrologEngine::tryCall(const std::string& module, const std::string& predicate, int arity,
                           const std::function<void(term_t)>& build_args, std::vector<PrologValue>& answer)
{
  attachThread();
  const StringBufferScope buffers;
  fid_t frame = PL_open_foreign_frame();
  term_t args = PL_new_term_refs(arity);
  try
  {
    build_args(args);
  }
  catch (const ReasonerError&)
  {
    PL_discard_foreign_frame(frame);
    throw;
  }
  std::vector<bool> unbound(static_cast<size_t>(arity));
  for (int i = 0; i < arity; ++i)
    unbound[static_cast<size_t>(i)] = PL_is_variable(args + i);
  qid_t query = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_EXT_STATUS, lookup(module, predicate, arity), args);
  const int status = PL_next_solution(query);
  std::string error;
  if (status == PL_S_EXCEPTION)
    error = exceptionText(PL_exception(query));
  const bool succeeded = status == PL_S_TRUE || status == PL_S_LAST;
  answer.assign(static_cast<size_t>(arity), PrologValue());
  if (succeeded)
    for (int i = 0; i < arity; ++i)
      if (unbound[static_cast<size_t>(i)])  // an input (the whole world, say) is not read back as text
        answer[static_cast<size_t>(i)] = readValue(args + i);
  PL_cut_query(query);
  PL_discard_foreign_frame(frame);
  if (!error.empty())
    throw ReasonerError(error);
  return succeeded;
}

std::vector<std::vector<PrologValue>> PrologEngine::solutions(const std::string& module, const std::string& predicate,
                                                              const std::vector<PrologArg>& args)
{
  attachThread();
  const StringBufferScope buffers;
  const int arity = static_cast<int>(args.size());
  fid_t frame = PL_open_foreign_frame();
  term_t terms = PL_new_term_refs(arity);
  try
  {
    for (int i = 0; i < arity; ++i)
      putArg(terms + i, args[static_cast<size_t>(i)]);
  }
  catch (const ReasonerError&)
  {
    PL_discard_foreign_frame(frame);
    throw;
  }
  qid_t query = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_EXT_STATUS, lookup(module, predicate, arity), terms);
  std::vector<std::vector<PrologValue>> rows;
  std::string error;
  for (;;)
  {
    const int status = PL_next_solution(query);
    if (status == PL_S_EXCEPTION)
    {
      error = exceptionText(PL_exception(query));
      break;
    }
    if (status == PL_S_FALSE)
      break;
    std::vector<PrologValue> row;
    row.reserve(args.size());
    for (int i = 0; i < arity; ++i)
      row.push_back(readValue(terms + i));
    rows.push_back(std::move(row));
    if (status == PL_S_LAST)
      break;
  }
  PL_cut_query(query);
  PL_discard_foreign_frame(frame);
  if (!error.empty())
    throw ReasonerError(error);
  return rows;
}

}  // namespace ontological_planner::core
