add_library(pv_batch STATIC frame_list.cpp sweep.cpp output_pattern.cpp task_selection.cpp frame_record.cpp
                            frame_writer.cpp job_plan.cpp job_work.cpp run_job.cpp renderer_slot.cpp scene_check.cpp sweep_names.cpp)
target_link_libraries(pv_batch PUBLIC pv_scene pv_render pv_augment PRIVATE Threads::Threads polyview_warnings)
