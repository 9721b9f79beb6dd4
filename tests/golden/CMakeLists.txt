# placeholder until golden cases exist
