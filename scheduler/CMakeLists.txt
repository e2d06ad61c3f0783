# ctvsim_scheduler: canonical job order, shards, early stop (with Student's t), progress, signals and
# the TBB pipeline.
# Runs jobs through a job function (engine_job.cpp binds it to engine::run); knows nothing of SQLite.
add_library(ctvsim_scheduler STATIC
  early_stop.cpp engine_job.cpp interrupt.cpp job_space.cpp pipeline.cpp progress.cpp shard.cpp student_t.cpp
  unsigned_text.cpp)
target_link_libraries(ctvsim_scheduler PUBLIC TBB::tbb Eigen3::Eigen)
ctvsim_link_existing(ctvsim_scheduler PUBLIC ctvsim_engine)
