// matrvo.InputError: the engine's InputError as a subclass of ValueError, with the same message
// and its three parts (file, field, reason) as attributes. std::invalid_argument (a stale handle,
// a bad parameter) becomes ValueError through pybind11's own translation.
#include <exception>

#include "bindings.hpp"
#include "matrvo/input_error.hpp"

namespace matrvo::python {

void bind_errors(py::module_& m) {
    // Never destroyed: the type must outlive every translation, up to interpreter shutdown.
    static auto* type = new py::exception<InputError>(m, "InputError", PyExc_ValueError);
    type->doc() =
        "Bad input (a shape's vertices, a scenario file): the message names the file (<input> "
        "for data given from Python), the field and the reason; also as .file, .field, .reason.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            py::object err = py::handle(type->ptr())(e.what());  // an instance, not a raise
            err.attr("file") = e.file();
            err.attr("field") = e.field();
            err.attr("reason") = e.reason();
            PyErr_SetObject(type->ptr(), err.ptr());
        }
    });
}

}  // namespace matrvo::python
