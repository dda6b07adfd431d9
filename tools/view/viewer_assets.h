#pragma once
/// @file viewer_assets.h
/// The viewer's page template and script (tools/view/viewer.html and viewer.js), compiled into
/// the program by embed_assets.cmake.

namespace lesplan::view {

/// viewer.html: placeholders @LESPLAN_TITLE@, @LESPLAN_DATA@, @LESPLAN_THREE@, @LESPLAN_ORBIT@
/// and @LESPLAN_VIEWER@, each once.
const char* viewerPageTemplate();
/// viewer.js.
const char* viewerScript();

}  // namespace lesplan::view
