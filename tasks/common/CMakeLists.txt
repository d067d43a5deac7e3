# What the task commands share: features from trajectories, the SVM, and the
# flow curves of the baselines.
egotask_add_library(ego_task_common
  SRCS
    displacement_curves.cc
    activity_features.cc
    svm_classifier.cc
    temporal_smoothing.cc
    activity_model.cc
    activity_plot.cc
    activity_labels.cc
  PUBLIC_DEPS
    ego_base
    ego_geometry
    ego_types
    nlohmann_json::nlohmann_json
    ${OpenCV_LIBS}
  PRIVATE_DEPS
    ego_datasets
    Libsvm::libsvm
)

egotask_add_test(displacement_curves_test SRCS displacement_curves_test.cc DEPS ego_task_common)
egotask_add_test(svm_classifier_test SRCS svm_classifier_test.cc DEPS ego_task_common)
egotask_add_test(activity_features_test SRCS activity_features_test.cc DEPS ego_task_common)
