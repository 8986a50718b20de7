// An ordinary shared library: the plugin manager must say it is not a plugin, and not load it.
extern "C" int tfd_test_not_a_plugin() { return 42; }
