#pragma once
// Each topic type's definition as IDL text, for readers that decode CDR from a schema rather than
// from compiled code: Foxglove and Lichtblick (WebSocket channels with schema encoding "omgidl"),
// MCAP files (schemas "omgidl"), and the SQLite recording's topics table.
//
// The schema is self-contained: the definitions of Common.idl first, then those of the file that
// defines the type, with every preprocessor line (#include, include guards) removed, since an
// omgidl schema is parsed without a preprocessor.
#include <string>

#include "swarm/dds/topics.hpp"

namespace swarm::dds {

struct IdlSchema {
  std::string name;  ///< the IDL type name, e.g. "swarm::msg::RobotPose" (no ROS 2 dds_ mangling)
  std::string text;  ///< the IDL definitions that make up the type, self-contained
};

/// The schema of a registered type name ("swarm::msg::dds_::RobotPose_" or
/// "swarm::msg::RobotPose"). Throws std::invalid_argument naming the type when no file of idl/
/// defines it.
const IdlSchema& idl_schema(const std::string& type_name);
/// The schema of a topic of the table.
inline const IdlSchema& idl_schema(const TopicSpec& spec) { return idl_schema(spec.type_name); }

}  // namespace swarm::dds
