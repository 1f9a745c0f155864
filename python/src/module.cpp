// slasim's Python module (`import slasim`, docs/python.md): the facade (slasim/api.hpp) and io's
// readers and JSON writers, with the results handed to Python as the command line's `--json`
// holds them: the same keys, nesting, units and numbers (the writer's own tree, converted node by
// node, never a second serialiser), the curves of each motion as numpy arrays.
//
// Threads: every computation runs with the GIL released; Python objects are built or read only
// while it is held. Bad input is slasim.InputError (a ValueError) with the command line's one
// line; plausibility warnings go through Python's warnings module as slasim.PlausibilityWarning.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <initializer_list>
#include <string_view>
#include <exception>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slasim/api.hpp"
#include "slasim/geometry.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/input_error.hpp"
#include "slasim/io/loads_writer.hpp"
#include "slasim/io/optimize_writer.hpp"
#include "slasim/io/study_inputs.hpp"
#include "slasim/io/study_writer.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/optimize.hpp"
#include "slasim/studies.hpp"

namespace py = pybind11;
using json = nlohmann::ordered_json;

namespace slasim::python {

namespace {

// The module's exception and warning classes (created in PYBIND11_MODULE, alive with it).
PyObject* g_input_error = nullptr;
PyObject* g_plausibility_warning = nullptr;

// The label a design given as a dict (or built from one) carries in messages, as the command
// line names a file.
const char* const kDictLabel = "design";
const char* const kTargetsDictLabel = "targets";
const char* const kLoadsDictLabel = "loads";
// Deeper than this a Python container is refused (the file readers refuse JSON nested deeper
// than 64 levels; a dict that contains itself would otherwise recurse for ever).
constexpr int kMaxDepth = 64;

// ---- errors ---------------------------------------------------------------------------------

// Whether the head of a message names a field ("hardpoints.upper_outer[1]") or a place in a text
// ("line 3, column 7"): the same rule as the server's error replies (src/serve/api_error.cpp).
bool isField(const std::string& head) {
  static const std::regex path(R"([A-Za-z_][A-Za-z0-9_.\[\]+-]*)");
  static const std::regex place(R"(line [0-9]+, column [0-9]+)");
  return std::regex_match(head, path) || std::regex_match(head, place);
}

// Raises slasim.InputError(message) with .file, .field and .problem split from the one line,
// `labels` being the files (paths or the dict labels) the call was given.
[[noreturn]] void raiseInputError(const std::string& message, const std::vector<std::string>& labels) {
  py::object file = py::none(), field = py::none();
  std::string rest = message;
  for (const std::string& label : labels)
    if (!label.empty() && rest.compare(0, label.size() + 2, label + ": ") == 0) {
      file = py::str(label);
      rest.erase(0, label.size() + 2);
      break;
    }
  if (file.is_none()) {  // an option named as the file ("options: ...", "metrics: ...")
    const auto colon = rest.find(": ");
    if (colon != std::string::npos && isField(rest.substr(0, colon))) {
      file = py::str(rest.substr(0, colon));
      rest.erase(0, colon + 2);
    }
  }
  const auto colon = rest.find(": ");
  if (colon != std::string::npos && isField(rest.substr(0, colon))) {
    field = py::str(rest.substr(0, colon));
    rest.erase(0, colon + 2);
  }
  py::object cls = py::reinterpret_borrow<py::object>(g_input_error);
  py::object error = cls(message);
  error.attr("file") = file;
  error.attr("field") = field;
  error.attr("problem") = py::str(rest);
  PyErr_SetObject(g_input_error, error.ptr());
  throw py::error_already_set();
}

// Runs f, turning slasim::InputError into slasim.InputError. The labels as views, copied only
// when f throws: every call of analyze() passes through here twice, and a list of strings made
// each time cost an allocation per label.
template <class F>
auto guarded(std::initializer_list<std::string_view> labels, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    raiseInputError(e.what(), std::vector<std::string>(labels.begin(), labels.end()));
  }
}

template <class F>
auto guarded(const std::vector<std::string>& labels, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    raiseInputError(e.what(), labels);
  }
}

// ---- Python -> JSON (designs and targets given as dicts) ------------------------------------

std::string member(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// A str as UTF-8; one that has none (a lone surrogate) is bad input, not a UnicodeEncodeError.
std::string utf8(py::handle h, const std::string& label, const std::string& path) {
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(h.ptr(), &size);
  if (!text) {
    PyErr_Clear();
    throw InputError(label, path, "holds a string that is not valid Unicode (a lone surrogate)");
  }
  return std::string(text, static_cast<std::size_t>(size));
}

json toJson(py::handle h, const std::string& label, const std::string& path, int depth) {
  if (depth > kMaxDepth)
    throw InputError(label, path, fmt::format("nested deeper than {} levels (does a dict or list contain itself?)", kMaxDepth));
  if (h.is_none()) return nullptr;
  if (PyBool_Check(h.ptr())) return h.cast<bool>();
  if (PyLong_Check(h.ptr())) {
    // Integers a double holds exactly are numbers; larger ones are refused rather than rounded.
    const long long v = PyLong_AsLongLong(h.ptr());
    if (v == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      throw InputError(label, path, "is an integer too large for a number of a design file");
    }
    return v;
  }
  if (PyFloat_Check(h.ptr())) {
    const double v = PyFloat_AsDouble(h.ptr());
    if (!std::isfinite(v)) throw InputError(label, path, fmt::format("must be a finite number, not {}", v));
    return v;
  }
  if (PyUnicode_Check(h.ptr())) return utf8(h, label, path);
  if (PyDict_Check(h.ptr())) {
    json out = json::object();
    for (auto item : py::reinterpret_borrow<py::dict>(h)) {
      if (!PyUnicode_Check(item.first.ptr()))
        throw InputError(label, path, fmt::format("has a key that is not a string: {}", py::repr(item.first).cast<std::string>()));
      const std::string key = utf8(item.first, label, path);
      out[key] = toJson(item.second, label, member(path, key), depth + 1);
    }
    return out;
  }
  if (PyList_Check(h.ptr()) || PyTuple_Check(h.ptr())) {
    json out = json::array();
    std::size_t i = 0;
    for (py::handle e : py::reinterpret_borrow<py::sequence>(h)) out.push_back(toJson(e, label, fmt::format("{}[{}]", path, i++), depth + 1));
    return out;
  }
  // numpy arrays and scalars (and anything else with tolist()): as the Python values they hold.
  if (py::hasattr(h, "tolist") && !py::isinstance<py::str>(h)) {
    py::object value = h.attr("tolist")();
    if (!value.is(h)) return toJson(value, label, path, depth + 1);
  }
  throw InputError(label, path, fmt::format("must be a JSON value (dict, list, str, number, bool or None), not {}",
                                            py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>()));
}

// ---- JSON -> Python -------------------------------------------------------------------------

// Builds Python objects from JSON with the C API directly (a result holds thousands: every
// point of every position is a list of three floats), each key of an object made once per
// document rather than once per position.
class PythonBuilder {
 public:
  py::object operator()(const json& j) {
    PyObject* o = build(j);
    if (!o) throw py::error_already_set();
    return py::reinterpret_steal<py::object>(o);
  }
  py::str key(const std::string& k) { return py::reinterpret_borrow<py::str>(keyObject(k)); }

 private:
  PyObject* keyObject(const std::string& k) {
    auto it = keys_.find(k);
    if (it == keys_.end()) it = keys_.emplace(k, py::str(k)).first;
    return it->second.ptr();
  }

  // A new reference, or nullptr with a Python error set (only when memory runs out).
  PyObject* build(const json& j) {
    switch (j.type()) {
      case json::value_t::boolean: return PyBool_FromLong(j.get<bool>() ? 1 : 0);
      case json::value_t::number_integer: return PyLong_FromLongLong(j.get<long long>());
      case json::value_t::number_unsigned: return PyLong_FromUnsignedLongLong(j.get<unsigned long long>());
      case json::value_t::number_float: return PyFloat_FromDouble(j.get<double>());
      case json::value_t::string: {
        const std::string& t = j.get_ref<const std::string&>();
        return PyUnicode_DecodeUTF8(t.data(), static_cast<Py_ssize_t>(t.size()), "replace");
      }
      case json::value_t::array: {
        PyObject* list = PyList_New(static_cast<Py_ssize_t>(j.size()));
        if (!list) return nullptr;
        Py_ssize_t i = 0;
        for (const json& e : j) {
          PyObject* item = build(e);
          if (!item) {
            Py_DECREF(list);
            return nullptr;
          }
          PyList_SET_ITEM(list, i++, item);
        }
        return list;
      }
      case json::value_t::object: {
        PyObject* dict = PyDict_New();
        if (!dict) return nullptr;
        for (const auto& [k, v] : j.items()) {
          PyObject* item = build(v);
          const int failed = item ? PyDict_SetItem(dict, keyObject(k), item) : -1;
          Py_XDECREF(item);
          if (failed) {
            Py_DECREF(dict);
            return nullptr;
          }
        }
        return dict;
      }
      default: Py_INCREF(Py_None); return Py_None;  // null (binary and discarded values are never written)
    }
  }

  std::unordered_map<std::string, py::str> keys_;
};

py::object toPython(const json& j) { return PythonBuilder()(j); }

// A list of numbers and nulls as a float64 array (NaN for null); std::nullopt if it holds
// anything else.
std::optional<py::array_t<double>> numericArray(const std::vector<const json*>& values) {
  for (const json* v : values)
    if (v && !v->is_number() && !v->is_null()) return std::nullopt;
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i)
    data[i] = values[i] && values[i]->is_number() ? values[i]->get<double>() : std::nan("");
  return out;
}

// Python's cyclic garbage collector paused while a result is built: a result is hundreds of
// objects, none in a cycle, and each collection they trigger would walk every object alive
// (every earlier result of a batch too).
class CollectorPause {
 public:
  CollectorPause() : was_enabled_(PyGC_Disable() != 0) {}
  ~CollectorPause() {
    if (was_enabled_) PyGC_Enable();
  }
  CollectorPause(const CollectorPause&) = delete;
  CollectorPause& operator=(const CollectorPause&) = delete;

 private:
  bool was_enabled_;
};

// ---- analyses as Python ---------------------------------------------------------------------

// The keys of results, each made once for the module's life (the registry's names are a
// bounded set) and found by the address and length of the static text io gives them as, in an
// open-addressing table that holds every key made: a result looks up some 250 keys, and a map's
// hash and bucket walk took 2 us of a call. Used only with the GIL held.
PyObject* keyOf(std::string_view k) {
  struct Slot {
    const char* data = nullptr;
    std::size_t size = 0;
    PyObject* key = nullptr;  // a reference held for the module's life
  };
  static std::vector<Slot> slots(1024);  // a power of two, at most half full
  static std::size_t used = 0;
  const auto home = [](const Slot& s, std::size_t mask) {
    // Fibonacci hashing: the literals' addresses differ in their low bits only.
    return static_cast<std::size_t>((reinterpret_cast<std::uintptr_t>(s.data) + s.size) * 0x9E3779B97F4A7C15ull >> 32) & mask;
  };
  const Slot wanted{k.data(), k.size(), nullptr};
  std::size_t mask = slots.size() - 1, i = home(wanted, mask);
  for (; slots[i].data; i = (i + 1) & mask)
    if (slots[i].data == k.data() && slots[i].size == k.size()) return slots[i].key;
  PyObject* o = PyUnicode_FromStringAndSize(k.data(), static_cast<Py_ssize_t>(k.size()));
  if (!o) throw py::error_already_set();
  PyUnicode_InternInPlace(&o);
  if (2 * (used + 1) > slots.size()) {  // grow: every key to its place in a table twice the size
    std::vector<Slot> bigger(2 * slots.size());
    mask = bigger.size() - 1;
    for (const Slot& s : slots)
      if (s.data) {
        std::size_t j = home(s, mask);
        while (bigger[j].data) j = (j + 1) & mask;
        bigger[j] = s;
      }
    slots.swap(bigger);
    for (i = home(wanted, mask); slots[i].data; i = (i + 1) & mask) {
    }
  }
  slots[i] = {k.data(), k.size(), o};
  ++used;
  return o;
}

// The moving points' names as a tuple of their keys, made once for each list of names (as
// keyOf, by the address and length of each name's static text) and shared by every result with
// those points: a tuple made per result was 2 MB of a 10,000-design batch's results. Used only
// with the GIL held.
py::tuple pointNames(const std::vector<std::string_view>& names) {
  struct Made {
    std::vector<std::string_view> names;
    PyObject* tuple;  // a reference held for the module's life
  };
  static std::vector<Made> made;  // a few: one per kind of corner and motion
  const auto same = [&](const Made& m) {
    return std::equal(m.names.begin(), m.names.end(), names.begin(), names.end(),
                      [](std::string_view a, std::string_view b) { return a.data() == b.data() && a.size() == b.size(); });
  };
  for (const Made& m : made)
    if (same(m)) return py::reinterpret_borrow<py::tuple>(m.tuple);
  py::tuple t(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) t[k] = py::reinterpret_borrow<py::object>(keyOf(names[k]));
  made.push_back({names, t.inc_ref().ptr()});
  return t;
}

// d[key] = value, stealing value.
void setItem(PyObject* d, PyObject* key, PyObject* value) {
  if (!value) throw py::error_already_set();
  const int failed = PyDict_SetItem(d, key, value);
  Py_DECREF(value);
  if (failed) throw py::error_already_set();
}

// A new dict made at the size of its n items: a result's dicts of twenty-odd items (its static
// values, summary and motions) would otherwise grow three times each, every item moved each
// time. _PyDict_NewPresized is CPython's own (what a dict display's bytecode used), exported but
// private, so only the versions that have it as in 3.11 use it; others get PyDict_New.
py::dict newDict(std::size_t n) {
#if PY_VERSION_HEX >= 0x030B0000 && PY_VERSION_HEX < 0x030D0000 && !defined(PYPY_VERSION)
  PyObject* d = _PyDict_NewPresized(static_cast<Py_ssize_t>(n));
#else
  (void)n;
  PyObject* d = PyDict_New();
#endif
  if (!d) throw py::error_already_set();
  return py::reinterpret_steal<py::dict>(d);
}

// The JSON's number: NaN (the JSON's null) as None.
PyObject* number(double x) {
  if (std::isnan(x)) Py_RETURN_NONE;
  return PyFloat_FromDouble(x);
}

// Which thread made the columns a result is built from: this one (analyze), or one of
// analyze_many's workers, whose memory the result must not keep (keptCopy).
enum class MadeBy { this_thread, a_worker };

// A vector of the columns that a result keeps: the vector itself, or, when a worker made it, a
// copy in this thread's memory. glibc's malloc gives each thread an arena of its own, and a
// batch whose results kept the workers' vectors had some 360 MB of them in the workers' arenas,
// between each analysis's scratch: grown a page at a time (55,000 mprotect calls a batch against
// 1,300-1,500 with the copies, strace -c), and, once freed, of no use to this thread (a loop of
// analyze() after the bench's batches took 450 MB anew: peak memory 1100-1180 MB against 640).
// The copies, 35 kB a design, leave the workers' arenas only the scratch, freed as each design
// is converted.
template <class T>
std::vector<T> keptCopy(std::vector<T>& v, MadeBy made_by) {
  return made_by == MadeBy::a_worker ? std::vector<T>(std::as_const(v)) : std::move(v);
}

// The numbers a motion's arrays are views of; the rest of its columns (names, flags) is read
// while the result is built and freed with the columns, not kept with the arrays.
struct MotionNumbers {
  std::vector<double> values, fvic, svic, points;
};

// A motion's numbers in a capsule that is the base of every array made of them: the arrays are
// views of io's numbers (no allocation of their own; they were a third of a call's Python
// objects' time), and the numbers are freed when the last of those arrays is.
py::capsule ownerOf(io::MotionColumns& m, MadeBy made_by) {
  auto held = std::make_unique<MotionNumbers>(MotionNumbers{keptCopy(m.values, made_by), keptCopy(m.fvic.xyz, made_by),
                                                            keptCopy(m.svic.xyz, made_by), keptCopy(m.point_xyz, made_by)});
  py::capsule owner(held.get(), [](void* p) { delete static_cast<MotionNumbers*>(p); });
  held.release();  // the capsule's now
  return owner;
}

// A float64 array of `shape` (at most 3 dimensions) over `data` (contiguous, row-major) in
// memory that `owner` keeps alive, its base; writeable or read-only. Made with numpy's own calls
// (through pybind11's table of them), not array_t's constructor: a result has sixty arrays, and
// the constructor's shape and stride vectors cost as much as the array.
py::array_t<double> viewOf(const double* data, std::initializer_list<py::ssize_t> shape, const py::capsule& owner, bool writeable) {
  auto& api = py::detail::npy_api::get();
  Py_intptr_t dims[3] = {0, 0, 0};
  int nd = 0;
  for (py::ssize_t d : shape) dims[nd++] = static_cast<Py_intptr_t>(d);
  PyObject* descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);  // stolen below
  if (!descr) throw py::error_already_set();
  // A column of no positions may have no storage: numpy then allocates its (empty) own, and
  // reads non-zero flags as a request for Fortran order, so it gets none and read-only is set
  // after.
  const int flags = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_ALIGNED_ |
                    (writeable ? py::detail::npy_api::NPY_ARRAY_WRITEABLE_ : 0);
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, nd, dims, nullptr, const_cast<double*>(data), data ? flags : 0, nullptr);
  if (!a) throw py::error_already_set();
  auto out = py::reinterpret_steal<py::array_t<double>>(a);
  if (!data && !writeable) py::detail::array_proxy(a)->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  if (data && api.PyArray_SetBaseObject_(a, owner.inc_ref().ptr()) != 0) throw py::error_already_set();  // steals the reference
  return out;
}

// The array, its data marked read-only (a sequence's array is what its positions read).
py::array_t<double> readOnly(py::array_t<double> a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// [x, y, z] as the JSON has it (null coordinates, which the core never writes, as None).
PyObject* xyzList(const double* x) {
  PyObject* list = PyList_New(3);
  if (!list) throw py::error_already_set();
  for (int c = 0; c < 3; ++c) {
    PyObject* v = number(x[c]);
    if (!v) {
      Py_DECREF(list);
      throw py::error_already_set();
    }
    PyList_SET_ITEM(list, c, v);
  }
  return list;
}

// A motion's `fvic` or `svic`: one [x, y, z] list or None per position, as the JSON's entries
// hold them, kept as one (n, 3) array (NaN rows where the JSON has null) and made into Python
// lists only when a position is read.
struct PointColumnPy {
  py::array_t<double> xyz;  // (n, 3)
  std::vector<unsigned char> defined;

  std::size_t size() const { return defined.size(); }
  py::object at(std::size_t i) const {
    if (!defined[i]) return py::none();
    return py::reinterpret_steal<py::object>(xyzList(xyz.data() + 3 * i));
  }
};

// A motion's `points`: one dict {name: [x, y, z]} per position, as the JSON's entries hold
// them, kept as one (n, k, 3) array with the k names and made into Python only when a position
// is read.
struct PointsColumnPy {
  py::tuple names;          // k str
  py::array_t<double> xyz;  // (n, k, 3)

  std::size_t size() const { return static_cast<std::size_t>(xyz.shape(0)); }
  py::object at(std::size_t i) const {
    const std::size_t k = names.size();
    py::dict out;
    for (std::size_t j = 0; j < k; ++j) setItem(out.ptr(), names[j].ptr(), xyzList(xyz.data() + 3 * (i * k + j)));
    return std::move(out);
  }
};

// Position i of a column of points as the JSON has it: [x, y, z] or None.
PyObject* pointOrNone(const io::PointColumn& c, std::size_t i) {
  if (!c.defined[i]) Py_RETURN_NONE;
  return xyzList(c.xyz.data() + 3 * i);
}

// A motion's fvic or svic: a read-only view of `xyz`, its numbers in `owner`, and the column's
// flags per position (nothing reads them in the column any more).
PointColumnPy pointColumn(io::PointColumn& c, const std::vector<double>& xyz, const py::capsule& owner, MadeBy made_by) {
  const auto n = static_cast<py::ssize_t>(c.defined.size());
  return {viewOf(xyz.data(), {n, 3}, owner, false), keptCopy(c.defined, made_by)};
}

// The analysis as Python: the keys of `analyze --json` in its order; `sweep`, `steer` and `roll`
// as dicts of columns, each numeric key a float64 array over the positions (NaN where the JSON
// has null), `points`, `fvic` and `svic` the sequences above. Each motion's columns move (or are
// copied) into the arrays' owner (ownerOf); the numeric arrays are writeable as fresh arrays
// would be (each result's memory is its own), the sequences' arrays read-only.
py::dict analysisToPython(io::AnalysisColumns&& t, MadeBy made_by) {
  CollectorPause no_collections;
  py::dict out = newDict(7 + t.motions.size());  // name, units, frame, side, static, summary, cornering_roll_center, the motions
  setItem(out.ptr(), keyOf(std::string_view("name")), PyUnicode_DecodeUTF8(t.name.data(), static_cast<Py_ssize_t>(t.name.size()), "replace"));
  for (const auto& [k, v] : {std::pair<std::string_view, std::string_view>{"units", t.units}, {"frame", t.frame}, {"side", t.side}})
    setItem(out.ptr(), keyOf(k), PyUnicode_FromStringAndSize(v.data(), static_cast<Py_ssize_t>(v.size())));

  py::dict statics = newDict(t.statics.size() + 2);
  for (const io::NamedValue& v : t.statics) setItem(statics.ptr(), keyOf(v.name), number(v.value));
  setItem(statics.ptr(), keyOf(std::string_view("fvic")), pointOrNone(t.static_fvic, 0));
  setItem(statics.ptr(), keyOf(std::string_view("svic")), pointOrNone(t.static_svic, 0));
  setItem(out.ptr(), keyOf(std::string_view("static")), statics.release().ptr());

  py::dict summary = newDict(t.summary.size());
  for (const io::NamedValue& v : t.summary) setItem(summary.ptr(), keyOf(v.name), number(v.value));
  setItem(out.ptr(), keyOf(std::string_view("summary")), summary.release().ptr());

  for (io::MotionColumns& m : t.motions) {
    const py::capsule owner = ownerOf(m, made_by);
    const MotionNumbers& x = *static_cast<const MotionNumbers*>(owner.get_pointer());
    py::dict cols = newDict(m.names.size() + 3);  // and fvic, svic, points
    const auto n = static_cast<py::ssize_t>(m.size);
    for (std::size_t j = 0; j < m.names.size(); ++j)
      setItem(cols.ptr(), keyOf(m.names[j]), viewOf(x.values.data() + j * m.size, {n}, owner, true).release().ptr());
    if (m.instant_centres) {
      setItem(cols.ptr(), keyOf(std::string_view("fvic")), py::cast(pointColumn(m.fvic, x.fvic, owner, made_by)).release().ptr());
      setItem(cols.ptr(), keyOf(std::string_view("svic")), py::cast(pointColumn(m.svic, x.svic, owner, made_by)).release().ptr());
    }
    if (m.points) {
      PointsColumnPy p{pointNames(m.point_names), viewOf(x.points.data(), {n, static_cast<py::ssize_t>(m.point_names.size()), 3}, owner, false)};
      setItem(cols.ptr(), keyOf(std::string_view("points")), py::cast(std::move(p)).release().ptr());
    }
    setItem(out.ptr(), keyOf(m.key), cols.release().ptr());
  }

  PyObject* cornering = PyList_New(static_cast<Py_ssize_t>(t.cornering_roll_center.size()));
  if (!cornering) throw py::error_already_set();
  setItem(out.ptr(), keyOf(std::string_view("cornering_roll_center")), cornering);  // out holds it now
  // The entries' four keys found once for the list's hundred items.
  PyObject* const travel = keyOf(std::string_view("travel"));
  PyObject* const roll_angle = keyOf(std::string_view("roll_angle"));
  PyObject* const lateral = keyOf(std::string_view("lateral"));
  PyObject* const height = keyOf(std::string_view("height"));
  for (std::size_t i = 0; i < t.cornering_roll_center.size(); ++i) {
    const io::CorneringColumns& rc = t.cornering_roll_center[i];
    PyObject* e = PyDict_New();
    if (!e) throw py::error_already_set();
    PyList_SET_ITEM(cornering, static_cast<Py_ssize_t>(i), e);
    setItem(e, travel, number(rc.travel));
    setItem(e, roll_angle, number(rc.roll_angle));
    setItem(e, lateral, number(rc.lateral));
    setItem(e, height, number(rc.height));
  }
  return out;
}

// ---- designs --------------------------------------------------------------------------------

// A design that passed every check of a design file, and the label its messages name: the path
// it was read from, or "design" for one given as a dict.
struct PyDesign {
  Design design;
  std::vector<Finding> warnings;
  std::string label;
};

// Emits each warning as slasim.PlausibilityWarning, or with strict refuses the design at the
// first, as `--strict` does. A design already loaded (emit false) was warned about then.
void emitWarnings(const PyDesign& d, bool strict, bool emit = true) {
  for (const Finding& f : d.warnings) {
    if (strict) throw InputError(d.label, f.field, f.message + " (a warning, an error with strict=True)");
    if (!emit) continue;
    const std::string line = InputError(d.label, f.field, f.message).what();
    if (PyErr_WarnEx(g_plausibility_warning, line.c_str(), 1) != 0) throw py::error_already_set();  // a filter made it an error
  }
}

// What a design argument is before it is read: a path, a dict's JSON text, or a design already read.
struct DesignSource {
  std::string path;  // when read from a file
  std::string text;  // when given as a dict
  const PyDesign* design = nullptr;
  std::string label;
};

bool isPathLike(py::handle h) { return PyUnicode_Check(h.ptr()) || py::hasattr(h, "__fspath__"); }

std::string fspath(py::handle h) {
  py::object p = py::module_::import("os").attr("fspath")(h);
  if (!PyUnicode_Check(p.ptr())) throw py::type_error("a design path must be a str or an os.PathLike giving a str");
  return p.cast<std::string>();
}

DesignSource sourceOf(py::handle h) {
  DesignSource s;
  if (py::isinstance<PyDesign>(h)) {
    s.design = &h.cast<const PyDesign&>();
    s.label = s.design->label;
  } else if (isPathLike(h)) {
    s.path = fspath(h);
    s.label = s.path;
  } else if (PyDict_Check(h.ptr())) {
    s.label = kDictLabel;
    s.text = guarded({s.label}, [&] { return toJson(h, s.label, "", 0).dump(); });
  } else {
    throw py::type_error(fmt::format("a design must be a path (str or os.PathLike), a dict or a slasim.Design, not {}",
                                     py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>()));
  }
  return s;
}

// Reads a source (no Python objects touched: may run without the GIL).
PyDesign readSource(const DesignSource& s) {
  if (s.design) return *s.design;
  api::CheckedDesign c = s.path.empty() ? api::parseDesign(s.text, s.label) : api::readDesign(s.path);
  return {std::move(c.design), std::move(c.warnings), s.label};
}

// A design argument read and checked, its warnings emitted (a Design given as such warned when it
// was loaded, and is not warned about again).
// loadInto() refers to a Design given as such (alive with the argument) and reads any other
// into `read`.
const PyDesign& loadInto(py::handle h, bool strict, std::optional<PyDesign>& read) {
  if (py::isinstance<PyDesign>(h)) {  // without sourceOf's copy of its label
    const PyDesign& given = h.cast<const PyDesign&>();
    guarded({given.label}, [&] { emitWarnings(given, strict, false); });
    return given;
  }
  const DesignSource s = sourceOf(h);
  read = guarded({s.label}, [&] {
    py::gil_scoped_release nogil;
    return readSource(s);
  });
  guarded({read->label}, [&] { emitWarnings(*read, strict); });
  return *read;
}

PyDesign load(py::handle h, bool strict) {
  std::optional<PyDesign> read;
  const PyDesign& d = loadInto(h, strict, read);
  return read ? std::move(*read) : d;
}

// A point in the design file's frame and side (what the file holds).
Vec3<double> fileFrame(const Design& d, const Vec3<double>& p) {
  return fromSlasim(d.frame, d.side == Side::Right ? mirrored(p) : p);
}

HardPoint pointNamed(const PyDesign& d, const std::string& name) {
  const std::optional<HardPoint> p = hardPointFromName(name);
  if (!p) throw InputError(d.label, "", fmt::format("unknown hard point \"{}\" (expected one of: {})", name, hardPointList()));
  if (!d.design.points.has(*p))
    throw InputError(d.label, io::designField(*p), fmt::format("the design does not give {}", name));
  return *p;
}

Vec3<double> vec3(py::handle h, const std::string& label, const std::string& field) {
  const json j = toJson(h, label, field, 0);
  if (!j.is_array() || j.size() != 3 || !std::all_of(j.begin(), j.end(), [](const json& c) { return c.is_number(); }))
    throw InputError(label, field, "must be 3 finite numbers [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// The design with one hard point moved, checked again by the design file's reader; its
// warnings are emitted as for a design loaded anew.
PyDesign withPoint(const PyDesign& d, const std::string& name, py::handle xyz, bool strict) {
  return guarded({d.label}, [&] {
    const HardPoint p = pointNamed(d, name);
    const Vec3<double> v = toSlasim(d.design.frame, vec3(xyz, d.label, io::designField(p)));
    Design moved = d.design;
    moved.hardpoints[p] = d.design.side == Side::Right ? mirrored(v) : v;
    api::CheckedDesign c = [&] {
      py::gil_scoped_release nogil;
      return api::checkDesign(moved, d.label);
    }();
    PyDesign out{std::move(c.design), std::move(c.warnings), d.label};
    emitWarnings(out, strict);
    return out;
  });
}

// ---- analyses -------------------------------------------------------------------------------

// What `slasim analyze --json` writes, in io's columns (runs without the GIL).
io::AnalysisColumns analysisColumns(const PyDesign& d, bool points) {
  const Analysis a = api::analyze(d.design);
  api::requireWholeMotions(d.label, d.design, a);
  return io::analysisColumns(d.design, a, points);
}

py::dict analyzeOne(py::handle h, bool strict, bool points) {
  std::optional<PyDesign> read;
  const PyDesign& d = loadInto(h, strict, read);
  io::AnalysisColumns columns = guarded({d.label}, [&] {
    py::gil_scoped_release nogil;
    return analysisColumns(d, points);
  });
  return analysisToPython(std::move(columns), MadeBy::this_thread);
}

// As `slasim tolerance --threads`: 0 (or None) for every core, at most 256.
int threadCount(std::optional<int> threads) {
  if (threads && (*threads < 0 || *threads > 256))
    throw InputError("threads", "", fmt::format("must be in [0, 256] (0: every core), not {}", *threads));
  const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return !threads || *threads == 0 ? all : *threads;
}

// analyze() of every design, in order. Worker threads read and analyse the designs without the
// GIL while this thread, with it, turns each finished analysis into Python objects and frees
// it; the workers keep at most kAhead analyses ahead of it, so that a batch of ten thousand
// never holds ten thousand analyses at once.
py::list analyzeMany(py::iterable designs, std::optional<int> threads, bool strict, bool points) {
  const int n_threads = guarded({}, [&] { return threadCount(threads); });
  if (PyUnicode_Check(designs.ptr()) || PyDict_Check(designs.ptr()) || py::hasattr(designs, "__fspath__"))
    throw py::type_error("analyze_many takes a list of designs (paths, dicts or slasim.Design), not one design");
  // With the GIL: what each argument is (a dict becomes its JSON text here).
  std::vector<py::object> keep;  // the Design objects referred to stay alive
  std::vector<DesignSource> sources;
  for (py::handle h : designs) {
    keep.push_back(py::reinterpret_borrow<py::object>(h));
    sources.push_back(sourceOf(h));
  }
  const std::size_t n = sources.size();
  struct Outcome {
    std::optional<PyDesign> design;  // read (its warnings are emitted in order afterwards)
    io::AnalysisColumns columns;
    std::string error;  // an InputError's line
    std::exception_ptr other;
    bool done = false;  // guarded by `mutex`
  };
  std::vector<Outcome> out(n);
  const std::size_t ahead = 16 * static_cast<std::size_t>(n_threads);
  std::mutex mutex;
  std::condition_variable finished, room;
  std::size_t converted = 0;  // guarded by `mutex`
  bool stop = false;          // guarded by `mutex`: the batch raised, the workers leave
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        room.wait(lock, [&] { return stop || i < converted + ahead; });
        if (stop) return;
      }
      Outcome& o = out[i];
      try {
        o.design = readSource(sources[i]);
        // A design refused by strict is not analysed (its warnings are known once read).
        if (!(strict && !o.design->warnings.empty())) o.columns = analysisColumns(*o.design, points);
      } catch (const InputError& e) {
        o.error = e.what();
      } catch (...) {
        o.other = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      o.done = true;
      finished.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(n_threads, static_cast<int>(n)); ++t) pool.emplace_back(work);
  // Whichever way this function leaves, the workers stop and are joined first.
  struct Joiner {
    std::vector<std::thread>& pool;
    std::mutex& mutex;
    bool& stop;
    std::condition_variable& room;
    ~Joiner() {
      {
        std::lock_guard<std::mutex> lock(mutex);
        stop = true;
      }
      room.notify_all();
      py::gil_scoped_release nogil;
      for (std::thread& t : pool) t.join();
    }
  } joiner{pool, mutex, stop, room};

  // In order, as a loop of analyze() would: warnings, then the first failure raises.
  py::list results(n);
  for (std::size_t i = 0; i < n; ++i) {
    Outcome& o = out[i];
    {
      py::gil_scoped_release nogil;
      if (i > 0) out[i - 1] = Outcome();  // freed without the GIL
      std::unique_lock<std::mutex> lock(mutex);
      finished.wait(lock, [&] { return o.done; });
    }
    if (o.design) guarded({sources[i].label}, [&] { emitWarnings(*o.design, strict, !sources[i].design); });
    if (!o.error.empty()) raiseInputError(o.error, {sources[i].label});
    if (o.other) std::rethrow_exception(o.other);
    results[i] = analysisToPython(std::move(o.columns), MadeBy::a_worker);
    {
      std::lock_guard<std::mutex> lock(mutex);
      converted = i + 1;
    }
    room.notify_all();
  }
  return results;
}

// ---- optimize, sensitivity, tolerance -------------------------------------------------------

// The label of targets given as a path or a dict.
std::string targetsLabel(py::handle targets) {
  if (isPathLike(targets)) return fspath(targets);
  if (PyDict_Check(targets.ptr())) return kTargetsDictLabel;
  throw py::type_error("targets must be a path (str or os.PathLike) or a dict");
}

// Targets given as a path or a dict, read against the design.
Problem readTargets(const PyDesign& d, py::handle targets, const std::string& label) {
  if (PyDict_Check(targets.ptr())) return io::parseProblem(d.design, toJson(targets, label, "", 0).dump(), label);
  py::gil_scoped_release nogil;
  return io::readProblem(d.design, label);
}

py::dict optimizeCall(py::handle design, py::handle targets, const std::string& mode, unsigned seed, int max_evals, bool strict) {
  const PyDesign d = load(design, strict);
  const std::string targets_label = targetsLabel(targets);
  const std::vector<std::string> labels = {d.label, targets_label};
  OptimizeResult result;
  Problem problem = guarded(labels, [&] { return readTargets(d, targets, targets_label); });
  std::atomic<bool> interrupted{false};
  guarded(labels, [&] {
    if (mode != "smallest-change" && mode != "least-squares")
      throw InputError("mode", "", fmt::format("must be \"smallest-change\" or \"least-squares\", not \"{}\"", mode));
    OptimizeOptions options;
    options.mode = mode == "least-squares" ? OptimizeMode::LeastSquares : OptimizeMode::SmallestChange;
    options.seed = seed;
    options.max_evaluations = max_evals;
    std::string invalid;
    if (!options.isValid(&invalid)) throw InputError("options", "", invalid);
    // Ctrl+C: the search polls Python's signal handlers now and then, with the GIL taken only
    // for that.
    std::atomic<int> polls{0};
    options.should_stop = [&] {
      if (interrupted) return true;
      if (++polls % 512 != 0) return false;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) interrupted = true;  // the handler's exception stays set
      return interrupted.load();
    };
    py::gil_scoped_release nogil;
    // The start must be measurable, as `slasim optimize` requires.
    bool assembles = false;
    const std::vector<double> at_start = reanalyseTargets(problem, problem.start(), &assembles);
    if (!assembles)
      throw InputError(d.label, "", "the start design cannot be analysed over the travel of the targeted motions "
                                    "(`slasim analyze` says where it binds)");
    for (std::size_t j = 0; j < at_start.size(); ++j)
      if (!std::isfinite(at_start[j]))
        throw InputError(targets_label, fmt::format("targets[{}]", j),
                         fmt::format("{} has no finite value for the start design", problem.targets[j].label()));
    result = optimize(problem, options);
  });
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt the handler raised
  py::dict out = toPython(json::parse(io::optimizeResultJson(problem, result, mode, seed)));
  // The design `--out` writes, as a slasim.Design (result["design"].to_dict() is that file).
  Design moved = problem.designAt(result.x);
  moved.name = d.design.name + " (optimized by slasim)";
  PyDesign nd = guarded({d.label}, [&] {
    api::CheckedDesign c = api::checkDesign(moved, d.label);
    return PyDesign{std::move(c.design), std::move(c.warnings), d.label};
  });
  out["design"] = py::cast(std::move(nd));
  return out;
}

std::vector<StatisticRef> statisticsOf(const PyDesign& d, py::handle metrics) {
  if (metrics.is_none()) return defaultStatistics(d.design.vehicle);
  std::string list;
  if (PyUnicode_Check(metrics.ptr())) {
    list = metrics.cast<std::string>();
  } else {
    for (py::handle m : metrics.cast<py::iterable>()) list += (list.empty() ? "" : ",") + m.cast<std::string>();
  }
  return io::parseStatisticList(list, d.design, "metrics");
}

py::dict sensitivityCall(py::handle design, py::handle metrics, bool strict) {
  const PyDesign d = load(design, strict);
  return guarded({d.label}, [&] {
    const std::vector<StatisticRef> statistics = statisticsOf(d, metrics);
    std::string text;
    {
      py::gil_scoped_release nogil;
      Feasibility why = Feasibility::Ok;
      const std::optional<Sensitivity> s = sensitivity(d.design, statistics, &why);
      if (!s) throw InputError(d.label, "", std::string("cannot evaluate the design: ") + std::string(describe(why)));
      text = io::sensitivityJson(d.design, *s);
    }
    const json doc = json::parse(text);
    py::dict out = toPython(doc);
    // The Jacobian as a 2-D array (rows: statistics, columns: coordinates), the values as 1-D.
    const std::size_t rows = doc["jacobian"].size(), cols = doc["coordinates"].size();
    py::array_t<double> jac({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
    auto m = jac.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t k = 0; k < cols; ++k) {
        const json& v = doc["jacobian"][i][k];
        m(i, k) = v.is_number() ? v.get<double>() : std::nan("");
      }
    out["jacobian"] = jac;
    std::vector<const json*> values;
    for (const json& v : doc["values"]) values.push_back(&v);
    out["values"] = *numericArray(values);
    return out;
  });
}

py::dict toleranceCall(py::handle design, double tolerance, py::handle per_point, const std::string& distribution, int samples,
                       std::uint64_t seed, int threads, py::handle metrics, bool strict) {
  const PyDesign d = load(design, strict);
  std::vector<std::string> labels = {d.label};
  std::string per_point_path;
  if (!per_point.is_none()) {
    if (!isPathLike(per_point)) throw py::type_error("per_point must be a path (str or os.PathLike) of a per-point tolerance file");
    per_point_path = fspath(per_point);
    labels.push_back(per_point_path);
  }
  return guarded(labels, [&] {
    // The command line's option checks, with the keywords' names.
    if (!(std::isfinite(tolerance) && tolerance > 0.0))
      throw InputError("tolerance", "", fmt::format("must be a positive finite number, not {}", tolerance));
    if (distribution != "uniform" && distribution != "normal")
      throw InputError("distribution", "", fmt::format("must be \"uniform\" or \"normal\", not \"{}\"", distribution));
    if (samples < 1 || samples > 10000000) throw InputError("samples", "", fmt::format("must be in [1, 10000000], not {}", samples));
    if (threads < 0 || threads > 256) throw InputError("threads", "", fmt::format("must be in [0, 256], not {}", threads));
    const std::vector<StatisticRef> statistics = statisticsOf(d, metrics);
    const double radius = makeCorner(d.design.hardpoints, d.design.layout).tyre_radius;
    if (tolerance > radius)
      throw InputError("tolerance", "", fmt::format("{:g} {} is larger than the wheel itself (its loaded radius is {:g} {})", tolerance,
                                                    name(d.design.units), radius, name(d.design.units)));
    ToleranceSpec spec;
    spec.distribution = distribution == "normal" ? Distribution::Normal : Distribution::Uniform;
    spec.samples = samples;
    spec.seed = seed;
    spec.threads = threads;
    std::string text;
    {
      py::gil_scoped_release nogil;
      spec.tolerance = io::readTolerances(tolerance, per_point_path, radius);
      ToleranceResult r;
      try {
        r = toleranceStudy(d.design, statistics, spec);
      } catch (const InputError&) {
        throw;
      } catch (const std::runtime_error& e) {
        throw InputError(d.label, "", e.what());
      }
      for (std::size_t i = 0; i < statistics.size(); ++i) {
        const StatisticSummary& st = r.statistics[i];
        for (double v : {st.nominal, st.mean, st.std, st.linear_std, st.min, st.max, st.p05, st.p95})
          if (!std::isfinite(v))
            throw InputError(d.label, "", fmt::format("{} has no finite spread at this tolerance", statistics[i].label()));
      }
      text = io::toleranceJson(d.design, statistics, spec, tolerance, r);
    }
    return py::dict(toPython(json::parse(text)));
  });
}

// ---- loads ----------------------------------------------------------------------------------

// Entries that share one nesting (the positions of a load case) as one dict of that nesting
// whose leaves are arrays over the entries: a leaf that is [x, y, z] at some entry an (n, 3)
// array (NaN rows where it is null), one that is a number or null an (n,) array (NaN for
// null), any other a list of the JSON's values.
py::object columnsOf(const std::vector<const json*>& entries, PythonBuilder& python) {
  const std::size_t n = entries.size();
  const json* first = nullptr;
  for (const json* e : entries)
    if (e && !e->is_null()) {
      first = e;
      break;
    }
  if (first && first->is_object()) {
    py::dict out;
    for (const auto& [key, ignored] : first->items()) {
      std::vector<const json*> column(n, nullptr);
      for (std::size_t i = 0; i < n; ++i)
        if (entries[i] && entries[i]->is_object()) {
          const auto it = entries[i]->find(key);
          if (it != entries[i]->end()) column[i] = &*it;
        }
      out[python.key(key)] = columnsOf(column, python);
    }
    return std::move(out);
  }
  const auto isNumber = [](const json* v) { return !v || v->is_null() || v->is_number(); };
  const auto isVector = [&](const json* v) { return v && v->is_array() && v->size() == 3 && std::all_of(v->begin(), v->end(), [](const json& c) { return c.is_number() || c.is_null(); }); };
  if (std::all_of(entries.begin(), entries.end(), isNumber)) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    double* x = a.mutable_data();
    for (std::size_t i = 0; i < n; ++i) x[i] = entries[i] && entries[i]->is_number() ? entries[i]->get<double>() : std::nan("");
    return std::move(a);
  }
  if (std::all_of(entries.begin(), entries.end(), [&](const json* v) { return !v || v->is_null() || isVector(v); })) {
    py::array_t<double> a({static_cast<py::ssize_t>(n), py::ssize_t{3}});
    double* x = a.mutable_data();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        const json* v = entries[i] && entries[i]->is_array() ? &(*entries[i])[c] : nullptr;
        x[3 * i + c] = v && v->is_number() ? v->get<double>() : std::nan("");
      }
    return std::move(a);
  }
  py::list out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = entries[i] ? python(*entries[i]) : py::none();
  return std::move(out);
}

// `slasim analyze CAR.json` of a vehicle file by its path: what `--json` writes, with each axle's
// and each body motion's lists as they are there (dicts of plain numbers; the car's lists are
// short). Warnings go through Python's warnings, as a design's do.
py::object analyzeVehicleCall(py::handle path_like, bool strict) {
  if (!isPathLike(path_like)) throw py::type_error("a vehicle file must be given by its path (str or os.PathLike)");
  const std::string path = fspath(path_like);
  return guarded({path}, [&] {
    std::string text;
    std::vector<VehicleFinding> warnings;
    {
      py::gil_scoped_release nogil;
      api::CheckedVehicle read = api::readVehicle(path);
      const VehicleAnalysis analysis = api::analyzeVehicle(read.vehicle);
      api::requireWholeBodyMotions(read.vehicle, analysis);
      warnings = std::move(read.warnings);
      for (VehicleFinding& f : api::vehicleWarnings(read.vehicle, analysis)) warnings.push_back(std::move(f));
      text = api::vehicleJson(read.vehicle, analysis);
    }
    for (const VehicleFinding& f : warnings) {
      if (strict) throw InputError(f.file, f.field, f.message + " (a warning, an error with strict=True)");
      const std::string line = InputError(f.file, f.field, f.message).what();
      if (PyErr_WarnEx(g_plausibility_warning, line.c_str(), 1) != 0) throw py::error_already_set();
    }
    return py::module_::import("json").attr("loads")(text);
  });
}

// `slasim loads` of a design: the load cases of `loads` (a loads file's path or its content as a
// dict) or, when None, the design's own; the result as `--json` writes it, each case's
// `positions` a dict of columns over the positions of the heave sweep.
py::dict loadsCall(py::handle design, py::handle loads, bool strict) {
  PyDesign d = load(design, strict);
  std::vector<std::string> labels = {d.label};
  std::string cases_label = d.label, path, text;
  if (!loads.is_none()) {
    if (isPathLike(loads)) {
      path = fspath(loads);
      cases_label = path;
    } else if (PyDict_Check(loads.ptr())) {
      cases_label = kLoadsDictLabel;
      text = guarded({cases_label}, [&] { return toJson(loads, cases_label, "", 0).dump(); });
    } else {
      throw py::type_error("loads must be a path (str or os.PathLike) of a loads file, a dict with its content, or None");
    }
    labels.push_back(cases_label);
  }
  return guarded(labels, [&] {
    json doc;
    {
      py::gil_scoped_release nogil;
      if (!path.empty()) api::readLoadsFile(path, d.design);
      if (!text.empty()) api::parseLoadsFile(text, cases_label, d.design);
      const api::MemberLoadsResult r = api::loads(d.design, d.label, cases_label);
      doc = io::loadsToJson(d.design, r.loads);
    }
    PythonBuilder python;
    py::dict out;
    for (const auto& [key, value] : doc.items()) {
      if (key != "loads") {
        out[python.key(key)] = python(value);
        continue;
      }
      py::list cases;
      for (const json& c : value) {
        py::dict one;
        for (const auto& [k, v] : c.items()) {
          if (k != "positions") {
            one[python.key(k)] = python(v);
            continue;
          }
          std::vector<const json*> entries;
          for (const json& e : v) entries.push_back(&e);
          one[python.key(k)] = columnsOf(entries, python);
        }
        cases.append(std::move(one));
      }
      out[python.key(key)] = std::move(cases);
    }
    return out;
  });
}

// Where the time of analyze() goes, for the benchmark (python/bench/bench.py): the median
// seconds of each step over n calls, each step timed in a loop of its own (so that one step
// does not leave the next a cold cache or a fragmented heap that a real call would not): the
// core's analysis (api::analyze and the check that every motion is whole), io's columns (and
// the summary values among them), the Python objects made from the columns (made and freed),
// and, for comparison, api::analysisJson (the text `--json` writes).
py::dict profileAnalyze(py::handle h, int n) {
  const PyDesign d = load(h, false);
  using clock = std::chrono::steady_clock;
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  const Analysis a = api::analyze(d.design);
  const io::AnalysisColumns columns = io::analysisColumns(d.design, a, true);
  // step(what prepare() made), prepare() run before the clock starts.
  const auto timedWith = [&](auto&& prepare, auto&& step) {
    std::vector<double> t;
    for (int i = 0; i < n; ++i) {
      auto prepared = prepare();
      const auto t0 = clock::now();
      step(prepared);
      t.push_back(std::chrono::duration<double>(clock::now() - t0).count());
    }
    return median(std::move(t));
  };
  const auto timed = [&](auto&& step) {
    return timedWith([] { return 0; }, [&](int) { step(); });
  };
  py::dict r;
  r["analysis"] = timed([&] {
    const Analysis x = api::analyze(d.design);
    api::requireWholeMotions(d.label, d.design, x);
  });
  r["columns"] = timed([&] { io::analysisColumns(d.design, a, true); });
  r["of_which_summary"] = timed([&] { summaryValues(d.design, a); });
  // The Python objects take the columns over (analysisToPython moves them into the arrays' owners):
  // each call is given a copy made before its clock starts.
  r["to_python"] = timedWith([&] { return columns; }, [&](io::AnalysisColumns& c) { analysisToPython(std::move(c), MadeBy::this_thread); });
  r["json_text"] = timed([&] { api::analysisJson(d.design, a); });
  return r;
}

}  // namespace

}  // namespace slasim::python

// The sequence protocol of a per-position column class C (its size() and at(i)): len, an index
// (negative from the end) or a slice, tolist, iteration and == with its list.
template <typename C>
void addSequence(py::class_<C>& cls, const char* tolist_doc) {
  const auto index = [](std::size_t n, py::ssize_t i) {
    if (i < 0) i += static_cast<py::ssize_t>(n);
    if (i < 0 || i >= static_cast<py::ssize_t>(n)) throw py::index_error("position index out of range");
    return static_cast<std::size_t>(i);
  };
  cls.def("__len__", &C::size)
      .def("__getitem__", [index](const C& c, py::ssize_t i) { return c.at(index(c.size(), i)); })
      .def("__getitem__",
           [](const C& c, const py::slice& sl) {
             py::list out;
             std::size_t start = 0, stop = 0, step = 0, n = 0;
             if (!sl.compute(c.size(), &start, &stop, &step, &n)) throw py::error_already_set();
             for (std::size_t k = 0; k < n; ++k, start += step) out.append(c.at(start));
             return out;
           })
      .def("tolist",
           [](const C& c) {
             py::list out(c.size());
             for (std::size_t i = 0; i < c.size(); ++i) out[i] = c.at(i);
             return out;
           },
           tolist_doc)
      .def("__iter__", [](py::object self) { return py::iter(self.attr("tolist")()); })
      .def("__eq__", [](py::object self, py::object other) {
        return py::bool_(self.attr("tolist")().equal(py::hasattr(other, "tolist") ? other.attr("tolist")() : other));
      });
}

PYBIND11_MODULE(_slasim, m) {
  using namespace slasim;
  using namespace slasim::python;
  m.doc() = "slasim: exact suspension kinematics (docs/python.md)";

  g_input_error = PyErr_NewExceptionWithDoc(
      "slasim.InputError",
      "Bad input: the command line's one line (FILE: FIELD: problem). Attributes: file, field (None when the message names no field) "
      "and problem.",
      PyExc_ValueError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  g_plausibility_warning = PyErr_NewExceptionWithDoc(
      "slasim.PlausibilityWarning",
      "A value that is possible but looks like a mistake (the command line's warning line); never changes a number.",
      PyExc_UserWarning, nullptr);
  m.add_object("PlausibilityWarning", py::handle(g_plausibility_warning));

  // The per-position points of a motion: sequences that read as the JSON's list (one value per
  // position), made from one array each.
  auto pointColumn = py::class_<PointColumnPy>(m, "PointColumn",
                            "A motion's fvic or svic: one [x, y, z] list (or None at infinity) per position, as the JSON's entries "
                            "hold it; .array is the (n, 3) float64 array, NaN rows where the JSON has null.")
      .def_property_readonly("array", [](const PointColumnPy& c) { return c.xyz; }, "(n, 3) float64, NaN rows where the JSON has null (read-only)")
      .def("__repr__", [](const PointColumnPy& c) { return fmt::format("<slasim.PointColumn of {} positions>", c.size()); })
      .def(py::pickle([](const PointColumnPy& c) { return py::make_tuple(c.xyz, py::bytes(reinterpret_cast<const char*>(c.defined.data()), c.defined.size())); },
                      [](const py::tuple& t) {
                        if (t.size() != 2) throw py::value_error("a pickled slasim.PointColumn is (array, defined)");
                        const std::string defined = t[1].cast<std::string>();
                        PointColumnPy c{readOnly(t[0].cast<py::array_t<double>>()), std::vector<unsigned char>(defined.begin(), defined.end())};
                        if (c.xyz.ndim() != 2 || c.xyz.shape(1) != 3 || static_cast<std::size_t>(c.xyz.shape(0)) != c.defined.size())
                          throw py::value_error("a pickled slasim.PointColumn's array is (n, 3) for n positions");
                        return c;
                      }));
  addSequence(pointColumn, "the JSON's list: [x, y, z] or None per position");
  auto pointsColumn = py::class_<PointsColumnPy>(m, "PointsColumn",
                             "A motion's points: one dict {name: [x, y, z]} per position, as the JSON's entries hold it; .names are "
                             "the k names and .array the (n, k, 3) float64 array.")
      .def_property_readonly("names", [](const PointsColumnPy& c) { return c.names; }, "the moving points' names, in the JSON's order")
      .def_property_readonly("array", [](const PointsColumnPy& c) { return c.xyz; }, "(n, k, 3) float64: position, point (as names), x y z (read-only)")
      .def("__repr__",
           [](const PointsColumnPy& c) { return fmt::format("<slasim.PointsColumn of {} positions x {} points>", c.size(), c.names.size()); })
      .def(py::pickle([](const PointsColumnPy& c) { return py::make_tuple(c.names, c.xyz); },
                      [](const py::tuple& t) {
                        if (t.size() != 2) throw py::value_error("a pickled slasim.PointsColumn is (names, array)");
                        PointsColumnPy c{py::tuple(t[0]), readOnly(t[1].cast<py::array_t<double>>())};
                        if (c.xyz.ndim() != 3 || c.xyz.shape(2) != 3 || static_cast<std::size_t>(c.xyz.shape(1)) != c.names.size())
                          throw py::value_error("a pickled slasim.PointsColumn's array is (n, k, 3) for k names");
                        return c;
                      }));
  addSequence(pointsColumn, "the JSON's list: a dict {name: [x, y, z]} per position");

  py::class_<PyDesign>(m, "Design", "A design that passed every check of a design file (slasim.load_design).")
      .def_property_readonly("name", [](const PyDesign& d) { return d.design.name; })
      .def_property_readonly("units", [](const PyDesign& d) { return std::string(name(d.design.units)); })
      .def_property_readonly("frame", [](const PyDesign& d) { return std::string(name(d.design.frame)); })
      .def_property_readonly("side", [](const PyDesign& d) { return std::string(name(d.design.side)); })
      .def_property_readonly("label", [](const PyDesign& d) { return d.label; }, "the file the design's messages name")
      .def_property_readonly(
          "warnings",
          [](const PyDesign& d) {
            std::vector<std::string> out;
            for (const Finding& f : d.warnings) out.push_back(InputError(d.label, f.field, f.message).what());
            return out;
          },
          "its plausibility warnings, each the command line's line")
      .def_property_readonly(
          "points",
          [](const PyDesign& d) {
            std::vector<std::string> out;
            for (int i = 0; i < kHardPointCount; ++i)
              if (d.design.points.has(static_cast<HardPoint>(i))) out.emplace_back(name(static_cast<HardPoint>(i)));
            return out;
          },
          "the names of the hard points the design gives")
      .def(
          "point",
          [](const PyDesign& d, const std::string& point) {
            const Vec3<double> v = guarded({d.label}, [&] { return fileFrame(d.design, d.design.hardpoints[pointNamed(d, point)]); });
            py::array_t<double> out(3);
            out.mutable_at(0) = v.x + 0.0;
            out.mutable_at(1) = v.y + 0.0;
            out.mutable_at(2) = v.z + 0.0;
            return out;
          },
          py::arg("name"), "a hard point [x, y, z] in the design file's frame, unit and side")
      .def(
          "with_point",
          [](const PyDesign& d, const std::string& point, py::handle xyz, bool strict) { return withPoint(d, point, xyz, strict); },
          py::arg("name"), py::arg("xyz"), py::kw_only(), py::arg("strict") = false,
          "a new design with one hard point moved (the file's frame, unit and side), checked like a design file")
      .def(
          "to_dict", [](const PyDesign& d) { return toPython(io::designToJson(d.design)); },
          "the design in the design-file format (what `slasim optimize --out` writes)")
      // Pickled as its design-file form and label (multiprocessing, copy.deepcopy): read back by
      // the same reader, its warnings kept but not emitted again.
      .def(py::pickle([](const PyDesign& d) { return py::make_tuple(io::designFileText(d.design), d.label); },
                      [](const py::tuple& t) {
                        if (t.size() != 2) throw py::value_error("a pickled slasim.Design is (design-file text, label)");
                        const std::string text = t[0].cast<std::string>(), label = t[1].cast<std::string>();
                        return guarded({label}, [&] {
                          api::CheckedDesign c = api::parseDesign(text, label);
                          return PyDesign{std::move(c.design), std::move(c.warnings), label};
                        });
                      }))
      .def("__repr__", [](const PyDesign& d) {
        return fmt::format("<slasim.Design '{}' ({}, {}, {} corner)>", d.design.name, name(d.design.units), name(d.design.frame),
                           name(d.design.side));
      });

  m.def(
      "load_design", [](py::handle design, bool strict) { return load(design, strict); }, py::arg("design"), py::kw_only(),
      py::arg("strict") = false, "Reads and checks a design file (a path) or a design given as a dict.");
  m.def("analyze", &analyzeOne, py::arg("design"), py::kw_only(), py::arg("strict") = false, py::arg("points") = true,
        "Every motion of a design, as `slasim analyze --json` writes it, the curves as numpy arrays (points=False: without "
        "each motion's `points`).");
  m.def("analyze_many", &analyzeMany, py::arg("designs"), py::kw_only(), py::arg("threads") = py::none(), py::arg("strict") = false,
        py::arg("points") = true, "analyze() of each design on `threads` threads (None or 0: every core), the results in order.");
  m.def("_profile_analyze", &profileAnalyze, py::arg("design"), py::arg("n") = 100);
  m.def("analyze_vehicle", &analyzeVehicleCall, py::arg("path"), py::kw_only(), py::arg("strict") = false,
        "A vehicle file's analysis (docs/vehicle.md) as `slasim analyze CAR.json --json` writes it: front, rear, vehicle.");
  m.def("loads", &loadsCall, py::arg("design"), py::arg("loads") = py::none(), py::kw_only(), py::arg("strict") = false,
        "`slasim loads`: the forces in the members under the design's load cases (or those of `loads`, a loads file's path or "
        "content), as `--json` writes them, each case's positions as columns of numpy arrays.");
  m.def("optimize", &optimizeCall, py::arg("design"), py::arg("targets"), py::kw_only(), py::arg("mode") = "smallest-change",
        py::arg("seed") = 1u, py::arg("max_evals") = 3000, py::arg("strict") = false,
        "`slasim optimize`: the result as `--json` writes it, and the new design under \"design\".");
  m.def("sensitivity", &sensitivityCall, py::arg("design"), py::kw_only(), py::arg("metrics") = py::none(), py::arg("strict") = false,
        "`slasim sensitivity`: exact derivatives of the statistics in every hard-point coordinate, as `--json` writes them.");
  m.def("tolerance", &toleranceCall, py::arg("design"), py::arg("tolerance"), py::kw_only(), py::arg("per_point") = py::none(),
        py::arg("distribution") = "uniform", py::arg("samples") = 10000, py::arg("seed") = 1u, py::arg("threads") = 0,
        py::arg("metrics") = py::none(), py::arg("strict") = false,
        "`slasim tolerance`: Monte Carlo of manufacturing tolerances beside the linear prediction, as `--json` writes it.");
}
