# The target cannot be called pcl_terrain_texton: that is the texton library's target name
# (pcl_terrain_add_module prefixes pcl_terrain_). The binary keeps the documented name.
pcl_terrain_add_app(pcl_terrain_texton_tool
  SOURCES main.cpp sample_sets.cpp cmd_train.cpp cmd_classify.cpp cmd_eval.cpp cmd_textonboost.cpp
    eval_methods.cpp eval_report.cpp eval_sweep.cpp
  DEPENDS pcl_terrain_cli pcl_terrain_options_texton pcl_terrain::texton CLI11::CLI11 nlohmann_json::nlohmann_json
  OUTPUT_NAME pcl_terrain_texton)
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(eval_sweep.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
