# SPDX-License-Identifier: MIT
autonav_tool(an-check)
autonav_tool(an-analyze)
autonav_tool(an-encode)
autonav_tool(an-render)
autonav_tool(an-solve)
autonav_tool(an-extract)
autonav_tool(an-plan)
autonav_tool(an-sim)
