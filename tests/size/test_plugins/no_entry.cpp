// A shared library without rebay's entry point (the loader must refuse it by name).
extern "C" __attribute__((visibility("default"))) int some_other_function() { return 42; }
