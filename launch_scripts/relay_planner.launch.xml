<launch>
  <!-- relay_planner with the paper's scenario; override any parameter with
       ros2 launch relay_planner relay_planner.launch.xml params_file:=/path/to/params.yaml -->
  <arg name="params_file" default="$(find-pkg-share relay_planner)/config/paper.yaml"/>
  <arg name="use_sim_time" default="false"/>
  <arg name="namespace" default=""/>
  <node pkg="relay_planner" exec="relay_planner_node" name="relay_planner" namespace="$(var namespace)" output="screen">
    <param from="$(var params_file)"/>
    <param name="use_sim_time" value="$(var use_sim_time)"/>
  </node>
</launch>
