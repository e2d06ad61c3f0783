# ctvsim_store: the SQLite results database (schema, writer thread, readers, merge).
# Knows nothing of physics: only the plain engine/run_result.hpp types.
add_library(ctvsim_store STATIC
  async_writer.cpp database_file.cpp database_lock.cpp merge.cpp output_file.cpp reader.cpp records.cpp results_database.cpp schema.cpp
  series_codec.cpp sqlite_handle.cpp utc_time.cpp)
target_link_libraries(ctvsim_store PUBLIC SQLite::SQLite3)
find_package(Threads REQUIRED)
target_link_libraries(ctvsim_store PUBLIC Threads::Threads)
