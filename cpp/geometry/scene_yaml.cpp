// placeholder: filled by the scene-loader work
