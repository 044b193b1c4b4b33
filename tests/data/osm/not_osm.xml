<?xml version="1.0"?>
<gpx version="1.1"><trk/></gpx>
