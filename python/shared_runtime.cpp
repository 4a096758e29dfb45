// libkanegen_pyruntime.so is the runtime archive linked whole (python/CMakeLists.txt). A shared
// library target needs a source of its own; this empty one is it.
