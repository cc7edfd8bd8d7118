#pragma once
#include <string>

#include <tinyxml2.h>

#include "def_reader.h"
#include "draw_state.h"
#include "point_grid.h"

namespace coast::gencase {

// Walks <commands><mainlist> (and <runlist> calls into named <list>s) in order, drawing into the grid.
class CommandRunner {
public:
    // outPrefix: folder and case name for <shapeout> files (e.g. "out/Case").
    CommandRunner(const tinyxml2::XMLElement* commands, DefReader& r, PointGrid& g, DrawState& s,
                  std::string outPrefix)
        : commands_(commands), r_(r), g_(g), s_(s), outPrefix_(std::move(outPrefix)) {}

    void runMain();

private:
    void runList(const tinyxml2::XMLElement* list, int depth);
    void run(const tinyxml2::XMLElement* e, int depth);
    void setDrawMode(const tinyxml2::XMLElement* e);
    void setShapeMode(const tinyxml2::XMLElement* e);
    void setMk(const tinyxml2::XMLElement* e, bool fluid);
    void setMkNext(const tinyxml2::XMLElement* e, bool fluid);
    void redrawNear(const tinyxml2::XMLElement* e);
    void drawPoint(const tinyxml2::XMLElement* e, const Double3& p);
    void shapeOut(const tinyxml2::XMLElement* e);
    void drawShape(const tinyxml2::XMLElement* e,
                   void (*draw)(const tinyxml2::XMLElement*, DefReader&, DrawState&, PointGrid&));
    void setActive(const tinyxml2::XMLElement* e);
    void setFreeDrawMode(const tinyxml2::XMLElement* e);
    void resetDraw(const tinyxml2::XMLElement* e);

    const tinyxml2::XMLElement* commands_;
    DefReader& r_;
    PointGrid& g_;
    DrawState& s_;
    std::string outPrefix_;
};

}  // namespace coast::gencase
