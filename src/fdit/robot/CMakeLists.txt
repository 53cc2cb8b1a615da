# FCL, urdfdom and TinyXML (urdfdom's own XML reader, for the joint-tree check before it) stay
# private: their headers appear only in robot_collision.cpp, robot_model.cpp and
# urdf_joint_tree.cpp.
fdit_add_library(robot FOLDER fdit/robot
  SOURCES forward_kinematics.cpp motion_bound.cpp robot_checker.cpp robot_collision.cpp
          robot_model.cpp robot_task.cpp urdf_joint_tree.cpp
  PUBLIC fdit::validity Eigen3::Eigen
  PRIVATE fdit::common fcl urdfdom::urdfdom_model PkgConfig::TINYXML)
