# SPDX-License-Identifier: MIT
autonav_tool(an-check)
autonav_tool(an-encode)
