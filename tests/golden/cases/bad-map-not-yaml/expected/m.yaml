image: [unclosed
