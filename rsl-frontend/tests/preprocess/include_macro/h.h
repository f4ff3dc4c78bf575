h_text
