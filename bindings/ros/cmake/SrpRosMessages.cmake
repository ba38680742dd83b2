# Message generation without catkin: Debian's genmsg tools run straight from CMake.
#   .action -> the seven action messages (actionlib_msgs' genaction.py, at configure time: its
#              outputs name the targets below)
#   .msg/.srv -> C++ headers (gencpp's gen_cpp.py) and, for the packages the Python tests
#              publish, Python modules (genpy's genmsg_py.py / gensrv_py.py)
# The message folders of the packages a definition uses come from the Debian ros-*-msgs packages
# (/usr/share/<package>/msg), found through each package's <package>-msg-paths.cmake.
find_program(SRP_ROS_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(SRP_GENACTION /usr/lib/actionlib_msgs/genaction.py)
set(SRP_GENCPP /usr/lib/gencpp/gen_cpp.py)
set(SRP_GENCPP_TEMPLATES /usr/share/gencpp)
set(SRP_GENPY_MSG /usr/lib/genpy/genmsg_py.py)
set(SRP_GENPY_SRV /usr/lib/genpy/gensrv_py.py)
foreach(tool SRP_GENACTION SRP_GENCPP SRP_GENPY_MSG)
  if(NOT EXISTS ${${tool}})
    message(FATAL_ERROR "SRP_BUILD_ROS needs ${${tool}} (Debian ros-message-generation, libactionlib-msgs-dev, "
                        "python3-genpy): run scripts/install-deps.sh --ros")
  endif()
endforeach()

# -I flags for the Debian message packages `deps`.
function(srp_ros_include_flags out)
  set(flags "")
  foreach(dep ${ARGN})
    set(dir /usr/share/${dep}/msg)
    if(NOT IS_DIRECTORY ${dir})
      message(FATAL_ERROR "SRP_BUILD_ROS: no message definitions of ${dep} in ${dir} (Debian package "
                          "ros-${dep}, with '_' as '-'): run scripts/install-deps.sh --ros")
    endif()
    list(APPEND flags "-I${dep}:${dir}")
  endforeach()
  set(${out} ${flags} PARENT_SCOPE)
endfunction()

# srp_ros_messages(PACKAGE <name> DIR <source folder with msg/ srv/ action/> DEPENDS <packages>
#                  [PYTHON]): generates into ${CMAKE_CURRENT_BINARY_DIR}/ros_include/<name>/ (and
# ros_python/<name>/ with PYTHON); the target srp_ros_msgs_<name> builds them.
function(srp_ros_messages)
  cmake_parse_arguments(A "PYTHON" "PACKAGE;DIR" "DEPENDS" ${ARGN})
  set(include_dir ${CMAKE_CURRENT_BINARY_DIR}/ros_include/${A_PACKAGE})
  set(action_msg_dir ${CMAKE_CURRENT_BINARY_DIR}/ros_actions/${A_PACKAGE}/msg)
  file(GLOB actions CONFIGURE_DEPENDS ${A_DIR}/action/*.action)
  file(GLOB msgs CONFIGURE_DEPENDS ${A_DIR}/msg/*.msg)
  file(GLOB srvs CONFIGURE_DEPENDS ${A_DIR}/srv/*.srv)
  foreach(action ${actions})
    execute_process(COMMAND ${SRP_ROS_PYTHON} ${SRP_GENACTION} ${action} -o ${action_msg_dir}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "genaction.py failed on ${action}: ${err}")
    endif()
    get_filename_component(name ${action} NAME_WE)
    foreach(part Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      list(APPEND msgs ${action_msg_dir}/${name}${part}.msg)
    endforeach()
  endforeach()
  srp_ros_include_flags(dep_flags ${A_DEPENDS})
  set(own_flags -I${A_PACKAGE}:${A_DIR}/msg)
  if(actions)
    list(APPEND own_flags -I${A_PACKAGE}:${action_msg_dir})
  endif()
  set(outputs "")
  foreach(def ${msgs} ${srvs})
    get_filename_component(name ${def} NAME_WE)
    set(template ${SRP_GENCPP_TEMPLATES}/msg.h.template)
    if(def MATCHES "\\.srv$")
      set(template ${SRP_GENCPP_TEMPLATES}/srv.h.template)
    endif()
    add_custom_command(OUTPUT ${include_dir}/${name}.h
      COMMAND ${SRP_ROS_PYTHON} ${SRP_GENCPP} ${def} ${own_flags} ${dep_flags} -p ${A_PACKAGE} -o ${include_dir}
              -e ${SRP_GENCPP_TEMPLATES}
      DEPENDS ${def} ${msgs} ${template}
      COMMENT "gencpp ${A_PACKAGE}/${name}" VERBATIM)
    list(APPEND outputs ${include_dir}/${name}.h)
  endforeach()
  if(A_PYTHON)
    set(py_dir ${CMAKE_CURRENT_BINARY_DIR}/ros_python/${A_PACKAGE})
    foreach(def ${msgs} ${srvs})
      get_filename_component(name ${def} NAME_WE)
      set(kind msg)
      set(generator ${SRP_GENPY_MSG})
      if(def MATCHES "\\.srv$")
        set(kind srv)
        set(generator ${SRP_GENPY_SRV})
      endif()
      add_custom_command(OUTPUT ${py_dir}/${kind}/_${name}.py
        COMMAND ${SRP_ROS_PYTHON} ${generator} ${def} ${own_flags} ${dep_flags} -p ${A_PACKAGE} -o ${py_dir}/${kind}
        DEPENDS ${def} ${msgs} COMMENT "genpy ${A_PACKAGE}/${name}" VERBATIM)
      list(APPEND outputs ${py_dir}/${kind}/_${name}.py)
    endforeach()
    # The package's __init__ modules (genpy's --initpy), after every module exists.
    add_custom_command(OUTPUT ${py_dir}/__init__.py
      COMMAND ${SRP_ROS_PYTHON} ${SRP_GENPY_MSG} --initpy -p ${A_PACKAGE} -o ${py_dir}/msg
      COMMAND ${SRP_ROS_PYTHON} ${SRP_GENPY_SRV} --initpy -p ${A_PACKAGE} -o ${py_dir}/srv
      COMMAND ${CMAKE_COMMAND} -E touch ${py_dir}/__init__.py
      DEPENDS ${outputs} COMMENT "genpy ${A_PACKAGE} modules" VERBATIM)
    list(APPEND outputs ${py_dir}/__init__.py)
  endif()
  add_custom_target(srp_ros_msgs_${A_PACKAGE} DEPENDS ${outputs})
endfunction()
