# placeholder until tests are written below
