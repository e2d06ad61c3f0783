# Tests of store/: schema, writer, writer thread, readers, merge, series codec, what may stand at a
# database path, the writer's lock, read-only opening, outputs that are inputs.
ctvsim_add_doctest(test_store
  SOURCES async_writer_test.cpp database_file_test.cpp database_lock_test.cpp merge_test.cpp
          output_file_test.cpp results_database_test.cpp series_codec_test.cpp sqlite_handle_test.cpp
  LIBS ctvsim_store ctvsim_test_support TIMEOUT 120)
