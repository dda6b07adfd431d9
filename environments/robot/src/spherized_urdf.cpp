// spherizedUrdf of sphere_model.h: a URDF whose collision volumes are a SphereModel's spheres.
#include <tinyxml2.h>

#include <charconv>
#include <string>

#include "lesplan/robot/sphere_model.h"

namespace lesplan {
namespace {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

/// The shortest text that reads back to x exactly.
std::string shortest(double x) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

/// <collision><origin xyz="..."/><geometry><sphere radius="..."/></geometry></collision>.
XMLElement* sphereCollision(tinyxml2::XMLDocument& doc, const Sphere& s) {
  XMLElement* collision = doc.NewElement("collision");
  XMLElement* origin = collision->InsertNewChildElement("origin");
  const std::string xyz =
      shortest(s.centre.x()) + " " + shortest(s.centre.y()) + " " + shortest(s.centre.z());
  origin->SetAttribute("xyz", xyz.c_str());
  origin->SetAttribute("rpy", "0 0 0");
  XMLElement* sphere =
      collision->InsertNewChildElement("geometry")->InsertNewChildElement("sphere");
  sphere->SetAttribute("radius", shortest(s.radius).c_str());
  return collision;
}

/// Replaces the <collision> children of `link` by one per sphere, where the first one was.
void replaceCollisions(tinyxml2::XMLDocument& doc, XMLElement* link,
                       const std::vector<Sphere>& spheres) {
  XMLNode* anchor = nullptr;  // insert after this node (nullptr: at the front)
  bool found = false;
  for (XMLElement* c = link->FirstChildElement("collision"); c;) {
    XMLElement* next = c->NextSiblingElement("collision");
    if (!found) {
      anchor = c->PreviousSibling();
      found = true;
    }
    link->DeleteChild(c);
    c = next;
  }
  for (const Sphere& s : spheres) {
    XMLElement* e = sphereCollision(doc, s);
    if (!found) {
      link->InsertEndChild(e);
    } else if (anchor) {
      link->InsertAfterChild(anchor, e);
    } else {
      link->InsertFirstChild(e);
    }
    anchor = e;
    found = true;
  }
}

}  // namespace

std::string spherizedUrdf(const std::string& urdfXml, const RobotModel& robot,
                          const SphereModel& model, const std::string& comment) {
  if (model.numLinks() != robot.numLinks()) {
    throw Error("spherizedUrdf: the sphere model has " + std::to_string(model.numLinks()) +
                " links, the robot " + std::to_string(robot.numLinks()));
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(urdfXml.c_str(), urdfXml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error("spherizedUrdf: malformed XML: " +
                std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  }
  XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "robot") {
    throw Error("spherizedUrdf: the root element must be <robot>");
  }
  for (XMLElement* link = root->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name) throw Error("spherizedUrdf: a <link> without a name");
    replaceCollisions(doc, link, model.spheres(robot.linkIndex(name)));
  }
  if (!comment.empty()) {
    if (comment.find("--") != std::string::npos) {
      throw Error("spherizedUrdf: an XML comment cannot contain '--'");
    }
    XMLNode* first = doc.FirstChild();
    if (first && first->ToDeclaration()) {
      doc.InsertAfterChild(first, doc.NewComment(comment.c_str()));
    } else {
      doc.InsertFirstChild(doc.NewComment(comment.c_str()));
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace lesplan
