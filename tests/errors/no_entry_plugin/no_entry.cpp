// A shared library that is not a rebay plug-in: it lacks the entry point rebay_plugin_register.
extern "C" int rebay_errors_test_not_a_plugin() { return 42; }
