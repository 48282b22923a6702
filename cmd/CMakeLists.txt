# SPDX-License-Identifier: MIT
autonav_tool(an-check)
