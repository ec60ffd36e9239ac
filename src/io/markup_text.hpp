// Text made safe inside XML and HTML markup: the VTK trajectory's collection file names
// its frames with it (io/vtk_trajectory.hpp), the report page every string it shows
// (run/report_page.hpp).
#pragma once

#include <string>
#include <string_view>

namespace granpipe {

/// `text` with & < > " ' replaced by &amp; &lt; &gt; &quot; &apos; (entities of XML and of
/// HTML5): safe as element content and inside a quoted attribute value.
std::string escape_markup(std::string_view text);

}  // namespace granpipe
