<?xml version="1.0" encoding="UTF-8"?>
<!-- IndoorKit's offline XML catalog: the schemaLocation URLs of the OGC and W3C schemas
     resolve to the copies in this directory, so validation never touches the network.
     Use: XML_CATALOG_FILES=<abs path of this file> xmllint -nonet -noout -schema XSD FILE -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog" prefer="system">
  <rewriteSystem systemIdStartString="http://schemas.opengis.net/" rewritePrefix="opengis/"/>
  <rewriteURI uriStartString="http://schemas.opengis.net/" rewritePrefix="opengis/"/>
  <rewriteSystem systemIdStartString="https://schemas.opengis.net/" rewritePrefix="opengis/"/>
  <rewriteURI uriStartString="https://schemas.opengis.net/" rewritePrefix="opengis/"/>
  <system systemId="http://www.w3.org/1999/xlink.xsd" uri="w3c/1999/xlink.xsd"/>
  <uri name="http://www.w3.org/1999/xlink.xsd" uri="w3c/1999/xlink.xsd"/>
  <system systemId="http://www.w3.org/2001/xml.xsd" uri="w3c/2001/xml.xsd"/>
  <uri name="http://www.w3.org/2001/xml.xsd" uri="w3c/2001/xml.xsd"/>
  <system systemId="http://docs.oasis-open.org/election/external/xAL.xsd" uri="oasis/election/external/xAL.xsd"/>
  <uri name="http://docs.oasis-open.org/election/external/xAL.xsd" uri="oasis/election/external/xAL.xsd"/>
</catalog>
