evogait_add_test(store_tests SOURCES store_test.cpp LIBS evogait_store SQLite::SQLite3)
