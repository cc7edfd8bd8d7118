#pragma once
#include <string>
#include <vector>

#include "../physics/damping_zone.h"
#include "coast/case_xml.h"

namespace coast::sph {

// <special><damping>: the <dampingzone> elements of a Case.xml, checked (a zone of no length, a negative
// reduction or an element sphcore does not model is an error naming its line).
std::vector<DampingZone> readDampingZones(const CaseXml& xml);

// One line per zone for Run.out.
std::vector<std::string> describeDampingZones(const std::vector<DampingZone>& zones);

}  // namespace coast::sph
