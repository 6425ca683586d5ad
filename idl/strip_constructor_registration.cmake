# Run after fastddsgen (cmake -DGEN_DIR=... -DNAMES=A,B -P this file).
# fastddsgen 2.x with -typeobject makes every constructor of every generated struct call
# register<File>Types(), which adds all TypeObjects of the file to the factory again: dozens of
# map lookups and string compares for each sample a reader takes or a writer builds (perf showed
# it as most of the planner's user time in the DDS loop). The project registers them once per
# process instead (swarm::msg::register_all_type_objects(), called by every Participant), so the
# calls are taken out of the constructors here. The generated files stay generated, never edited
# by hand or committed.
string(REPLACE "," ";" names "${NAMES}")
foreach(name ${names})
  set(file ${GEN_DIR}/${name}.cxx)
  file(READ ${file} text)
  string(REGEX REPLACE "    // Just to register all known types\n    register[A-Za-z]+Types\\(\\);\n"
         "    // TypeObjects: registered once per process (idl/strip_constructor_registration.cmake)\n"
         stripped "${text}")
  string(REGEX MATCH "register[A-Za-z]+Types\\(\\);" left "${stripped}")
  if(left)
    message(FATAL_ERROR "${file}: a constructor still calls ${left} (fastddsgen's output changed)")
  endif()
  file(WRITE ${file} "${stripped}")
endforeach()
