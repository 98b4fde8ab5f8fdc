// Finishing Cairo's PDF with qpdf: the print boxes, page labels, reading direction, date form
// and output intent Cairo 1.16 cannot write, PDF/X-4 for a print shop, and a deterministic /ID
// so the same book gives the same bytes.

// This code uses std::shared_ptr throughout, as qpdf 11 asks (qpdf/PointerHolder.hh).
#define POINTERHOLDER_TRANSITION 4
#include <cairo-pdf.h>

#include <qpdf/Buffer.hh>
#include <qpdf/QPDF.hh>
#include <qpdf/QPDFObjectHandle.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFPageObjectHelper.hh>
#include <qpdf/QPDFWriter.hh>
#include <set>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "publish/outputs.h"
#include "publish/pango_text.h"

namespace gamecomic::publish {
namespace {

QPDFObjectHandle box(double llx, double lly, double urx, double ury) {
  return QPDFObjectHandle::newArray(QPDFObjectHandle::Rectangle(llx, lly, urx, ury));
}

// /PageLabels: one range per run of story pages, a prefix-only label for other pages.
QPDFObjectHandle pageLabels(const Book& book, const std::vector<size_t>& pages) {
  QPDFObjectHandle numbers = QPDFObjectHandle::newArray();
  for (size_t i = 0; i < pages.size(); ++i) {
    const BookPage& page = book.pages[pages[i]];
    const BookPage* before = i > 0 ? &book.pages[pages[i - 1]] : nullptr;
    QPDFObjectHandle label = QPDFObjectHandle::newDictionary();
    if (page.kind == PageKind::kStory && page.number > 0) {
      const bool continues =
          before && before->kind == PageKind::kStory && before->number + 1 == page.number;
      if (continues) continue;
      label.replaceKey("/S", QPDFObjectHandle::newName("/D"));
      label.replaceKey("/St", QPDFObjectHandle::newInteger(page.number));
    } else {
      label.replaceKey("/P", QPDFObjectHandle::newUnicodeString(page.label));
    }
    numbers.appendItem(QPDFObjectHandle::newInteger(static_cast<long long>(i)));
    numbers.appendItem(label);
  }
  QPDFObjectHandle labels = QPDFObjectHandle::newDictionary();
  labels.replaceKey("/Nums", numbers);
  return labels;
}

QPDFObjectHandle name(const char* text) { return QPDFObjectHandle::newName(text); }

// An ICC profile as a PDF stream of `components` colour components.
QPDFObjectHandle iccStream(QPDF& pdf, const std::string& profile, int components) {
  QPDFObjectHandle stream = QPDFObjectHandle::newStream(&pdf, profile);
  stream.getDict().replaceKey("/N", QPDFObjectHandle::newInteger(components));
  return stream;
}

QPDFObjectHandle outputIntent(QPDF& pdf, QPDFObjectHandle profile, const std::string& condition,
                              const std::string& info) {
  QPDFObjectHandle intent = QPDFObjectHandle::newDictionary();
  intent.replaceKey("/Type", name("/OutputIntent"));
  intent.replaceKey("/S", name("/GTS_PDFX"));
  intent.replaceKey("/OutputConditionIdentifier", QPDFObjectHandle::newString(condition));
  intent.replaceKey("/Info", QPDFObjectHandle::newString(info));
  intent.replaceKey("/RegistryName", QPDFObjectHandle::newString("http://www.color.org"));
  intent.replaceKey("/DestOutputProfile", profile);
  QPDFObjectHandle intents = QPDFObjectHandle::newArray();
  intents.appendItem(pdf.makeIndirectObject(intent));
  return intents;
}

bool isName(QPDFObjectHandle object, const char* text) {
  return object.isName() && object.getName() == text;
}

// Whether a resource dictionary draws anything with transparency: a constant alpha below 1,
// a soft mask or a blend mode in a graphics state, an image with a mask, in it or in the forms
// and patterns it draws.
bool drawsTransparency(QPDFObjectHandle resources, std::set<QPDFObjGen>& seen) {
  if (!resources.isDictionary()) return false;
  if (resources.isIndirect() && !seen.insert(resources.getObjGen()).second) return false;
  QPDFObjectHandle states = resources.getKey("/ExtGState");
  if (states.isDictionary()) {
    for (auto [key, state] : states.getDictAsMap()) {
      if (!state.isDictionary()) continue;
      for (const char* alpha : {"/ca", "/CA"}) {
        QPDFObjectHandle value = state.getKey(alpha);
        if (value.isNumber() && value.getNumericValue() < 1) return true;
      }
      QPDFObjectHandle mask = state.getKey("/SMask");
      if (!mask.isNull() && !isName(mask, "/None")) return true;
      QPDFObjectHandle blend = state.getKey("/BM");
      if (!blend.isNull() && !isName(blend, "/Normal") && !isName(blend, "/Compatible"))
        return true;
    }
  }
  for (const char* kind : {"/XObject", "/Pattern"}) {
    QPDFObjectHandle objects = resources.getKey(kind);
    if (!objects.isDictionary()) continue;
    for (auto [key, object] : objects.getDictAsMap()) {
      if (!object.isStream() && !object.isDictionary()) continue;
      QPDFObjectHandle dict = object.isStream() ? object.getDict() : object;
      if (isName(dict.getKey("/Subtype"), "/Image") &&
          (!dict.getKey("/SMask").isNull() || !dict.getKey("/Mask").isNull()))
        return true;
      if (dict.hasKey("/Group") || drawsTransparency(dict.getKey("/Resources"), seen)) return true;
    }
  }
  return false;
}

// PDF/X-4 leaves no device colour that the output intent does not define: Cairo's DeviceRGB
// becomes the sRGB profile, in images, shadings and groups by name and in content streams by
// a DefaultRGB colour space in every resource dictionary.
void defineDeviceRgb(QPDF& pdf, const std::string& srgb) {
  QPDFObjectHandle space = QPDFObjectHandle::newArray();
  space.appendItem(name("/ICCBased"));
  space.appendItem(pdf.makeIndirectObject(iccStream(pdf, srgb, 3)));
  space = pdf.makeIndirectObject(space);
  auto replaceDeviceRgb = [&](QPDFObjectHandle dict, const char* key) {
    if (isName(dict.getKey(key), "/DeviceRGB")) dict.replaceKey(key, space);
  };
  auto defineIn = [&](QPDFObjectHandle resources) {
    if (!resources.isDictionary()) return;
    QPDFObjectHandle spaces = resources.getKey("/ColorSpace");
    if (!spaces.isDictionary()) {
      spaces = QPDFObjectHandle::newDictionary();
      resources.replaceKey("/ColorSpace", spaces);
    }
    spaces.replaceKey("/DefaultRGB", space);
  };
  for (QPDFObjectHandle object : pdf.getAllObjects()) {
    if (!object.isStream() && !object.isDictionary()) continue;
    QPDFObjectHandle dict = object.isStream() ? object.getDict() : object;
    replaceDeviceRgb(dict, "/ColorSpace");
    QPDFObjectHandle group = dict.getKey("/Group");
    if (group.isDictionary()) replaceDeviceRgb(group, "/CS");
    if (dict.hasKey("/Resources")) defineIn(dict.getKey("/Resources"));
    // Shadings and patterns inside a resource dictionary are direct objects there.
    for (const char* kind : {"/Shading", "/Pattern"}) {
      QPDFObjectHandle resources = dict.getKey("/Resources");
      if (!resources.isDictionary() || !resources.getKey(kind).isDictionary()) continue;
      for (auto [key, item] : resources.getKey(kind).getDictAsMap()) {
        if (item.isDictionary()) replaceDeviceRgb(item, "/ColorSpace");
      }
    }
  }
}

std::string infoText(QPDFObjectHandle info, const char* key) {
  QPDFObjectHandle value = info.getKey(key);
  return value.isString() ? value.getUTF8Value() : "";
}

// A UUID made from the document's bytes, so the same book has the same ids.
std::string uuidOf(const std::string& bytes, const std::string& salt) {
  const std::string hex =
      ContentHash().add(salt).add(bytes).hex() + ContentHash().add(bytes).add(salt).hex();
  return "uuid:" + hex.substr(0, 8) + "-" + hex.substr(8, 4) + "-" + hex.substr(12, 4) + "-" +
         hex.substr(16, 4) + "-" + hex.substr(20, 12);
}

// The XMP packet PDF/X-4 asks for, saying what the document information says.
std::string xmpPacket(QPDFObjectHandle info, const BookDate& date, const std::string& id) {
  const std::string when = date.iso() + "Z";
  auto alt = [](const std::string& text) {
    return "<rdf:Alt><rdf:li xml:lang=\"x-default\">" + xmlEscaped(text) + "</rdf:li></rdf:Alt>";
  };
  return "<?xpacket begin=\"\xEF\xBB\xBF\" id=\"W5M0MpCehiHzreSzNTczkc9d\"?>\n"
         "<x:xmpmeta xmlns:x=\"adobe:ns:meta/\">\n"
         "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\">\n"
         "<rdf:Description rdf:about=\"\"\n"
         "  xmlns:dc=\"http://purl.org/dc/elements/1.1/\"\n"
         "  xmlns:xmp=\"http://ns.adobe.com/xap/1.0/\"\n"
         "  xmlns:xmpMM=\"http://ns.adobe.com/xap/1.0/mm/\"\n"
         "  xmlns:pdf=\"http://ns.adobe.com/pdf/1.3/\"\n"
         "  xmlns:pdfxid=\"http://www.npes.org/pdfx/ns/id/\">\n"
         "<dc:format>application/pdf</dc:format>\n"
         "<dc:title>" +
         alt(infoText(info, "/Title")) +
         "</dc:title>\n"
         "<dc:creator><rdf:Seq><rdf:li>" +
         xmlEscaped(infoText(info, "/Author")) +
         "</rdf:li></rdf:Seq></dc:creator>\n"
         "<dc:description>" +
         alt(infoText(info, "/Subject")) +
         "</dc:description>\n"
         "<pdf:Keywords>" +
         xmlEscaped(infoText(info, "/Keywords")) +
         "</pdf:Keywords>\n"
         "<pdf:Producer>" +
         xmlEscaped(infoText(info, "/Producer")) +
         "</pdf:Producer>\n"
         "<pdf:Trapped>False</pdf:Trapped>\n"
         "<xmp:CreatorTool>" +
         xmlEscaped(infoText(info, "/Creator")) +
         "</xmp:CreatorTool>\n"
         "<xmp:CreateDate>" +
         when +
         "</xmp:CreateDate>\n"
         "<xmp:ModifyDate>" +
         when +
         "</xmp:ModifyDate>\n"
         "<xmp:MetadataDate>" +
         when +
         "</xmp:MetadataDate>\n"
         "<xmpMM:DocumentID>" +
         id +
         "</xmpMM:DocumentID>\n"
         "<xmpMM:InstanceID>" +
         id +
         "</xmpMM:InstanceID>\n"
         "<xmpMM:VersionID>1</xmpMM:VersionID>\n"
         "<xmpMM:RenditionClass>default</xmpMM:RenditionClass>\n"
         "<pdfxid:GTS_PDFXVersion>PDF/X-4</pdfxid:GTS_PDFXVersion>\n"
         "</rdf:Description>\n"
         "</rdf:RDF>\n"
         "</x:xmpmeta>\n"
         "<?xpacket end=\"w\"?>";
}

// PDF/X-4 (ISO 15930-7): the version in the document information and in XMP metadata, trapping
// said, the printer's CMYK profile as the output intent, every RGB colour defined by sRGB.
void makePdfX4(QPDF& pdf, QPDFObjectHandle info, const BookDate& date, const PdfColours& colours,
               const std::string& source) {
  info.replaceKey("/GTS_PDFXVersion", QPDFObjectHandle::newString("PDF/X-4"));
  info.replaceKey("/Trapped", name("/False"));
  QPDFObjectHandle root = pdf.getRoot();
  root.replaceKey("/OutputIntents",
                  outputIntent(pdf, pdf.makeIndirectObject(iccStream(pdf, colours.printer, 4)),
                               kPrinterCondition, kPrinterConditionInfo));
  defineDeviceRgb(pdf, colours.rgb);
  QPDFObjectHandle metadata =
      QPDFObjectHandle::newStream(&pdf, xmpPacket(info, date, uuidOf(source, "document")));
  metadata.getDict().replaceKey("/Type", name("/Metadata"));
  metadata.getDict().replaceKey("/Subtype", name("/XML"));
  root.replaceKey("/Metadata", metadata);
}

// What every PDF of a book gets: the dates in the D: form (Cairo 1.16 writes them without
// it), no transparency group on a page that draws no transparency, the output intent (PDF/X-4
// where the colours ask for it), and the bytes written with a deterministic /ID.
std::string finish(QPDF& pdf, const BookDate& date, const PdfColours& colours,
                   const std::string& source) {
  QPDFObjectHandle info = pdf.getTrailer().getKey("/Info");
  if (!info.isDictionary()) {
    info = pdf.makeIndirectObject(QPDFObjectHandle::newDictionary());
    pdf.getTrailer().replaceKey("/Info", info);
  }
  info.replaceKey("/CreationDate", QPDFObjectHandle::newString(date.pdf()));
  info.replaceKey("/ModDate", QPDFObjectHandle::newString(date.pdf()));
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    std::set<QPDFObjGen> seen;
    if (object.hasKey("/Group") && !drawsTransparency(page.getAttribute("/Resources", false), seen))
      object.removeKey("/Group");
  }
  QPDFObjectHandle root = pdf.getRoot();
  if (!colours.printer.empty()) {
    makePdfX4(pdf, info, date, colours, source);
  } else if (!colours.rgb.empty()) {
    // What the colours mean, for a print shop: sRGB.
    root.replaceKey("/OutputIntents", outputIntent(pdf, iccStream(pdf, colours.rgb, 3),
                                                   "sRGB IEC61966-2.1", "sRGB IEC61966-2.1"));
  }
  QPDFWriter writer(pdf);
  writer.setOutputMemory();
  writer.setDeterministicID(true);
  writer.setStreamDataMode(qpdf_s_preserve);  // Cairo's streams are compressed already
  if (!colours.printer.empty()) writer.setMinimumPDFVersion("1.6");  // PDF/X-4's base
  writer.write();
  auto buffer = writer.getBufferSharedPointer();
  return std::string(reinterpret_cast<const char*>(buffer->getBuffer()), buffer->getSize());
}

}  // namespace

void setPdfMetadata(cairo_surface_t* pdf, const Book& book, const PublishStyle& style,
                    const std::vector<std::string>& keywords, const BookDate& date) {
  const std::string title = book.title.empty() ? "A GameComic" : book.title;
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_AUTHOR, style.author.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_SUBJECT, style.subject.c_str());
  std::string words = style.keywords;
  for (const std::string& word : keywords) {
    if (!word.empty()) words += (words.empty() ? "" : ", ") + word;
  }
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_KEYWORDS, words.c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, "GameComic");
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATE_DATE, date.iso().c_str());
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_MOD_DATE, date.iso().c_str());
}

std::string finishPdf(const std::string& cairoPdf, const Book& book, const BookDate& date,
                      const PdfColours& colours, const std::vector<size_t>& pages) {
  QPDF pdf;
  pdf.setSuppressWarnings(true);
  pdf.processMemoryFile("book.pdf", cairoPdf.data(), cairoPdf.size());
  const PageGeometry& g = book.geometry;
  const double top = g.bleed + g.slug;
  size_t index = 0;
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    const double left = g.trimLeft(index++);
    object.replaceKey("/TrimBox", box(left, top, left + g.width, top + g.height));
    object.replaceKey("/BleedBox",
                      box(g.slug, g.slug, g.mediaWidth() - g.slug, g.mediaHeight() - g.slug));
  }
  QPDFObjectHandle root = pdf.getRoot();
  root.replaceKey("/PageLabels", pageLabels(book, pages));
  root.replaceKey("/PageMode",
                  QPDFObjectHandle::newName(book.scenes.empty() ? "/UseNone" : "/UseOutlines"));
  if (g.rightToLeft) {
    QPDFObjectHandle preferences = QPDFObjectHandle::newDictionary();
    preferences.replaceKey("/Direction", QPDFObjectHandle::newName("/R2L"));
    root.replaceKey("/ViewerPreferences", preferences);
  }
  return finish(pdf, date, colours, cairoPdf);
}

std::string finishCoverPdf(const std::string& cairoPdf, const Book& book, double spine,
                           const BookDate& date, const PdfColours& colours) {
  QPDF pdf;
  pdf.setSuppressWarnings(true);
  pdf.processMemoryFile("cover.pdf", cairoPdf.data(), cairoPdf.size());
  const PageGeometry& g = book.geometry;
  const double edge = g.bleed + g.slug;
  const double width = 2 * g.width + spine;
  for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
    QPDFObjectHandle object = page.getObjectHandle();
    object.replaceKey("/TrimBox", box(edge, edge, edge + width, edge + g.height));
    object.replaceKey("/BleedBox",
                      box(g.slug, g.slug, edge + width + g.bleed, edge + g.height + g.bleed));
  }
  return finish(pdf, date, colours, cairoPdf);
}

std::string printerProfile(const std::string& styleName) {
  const std::filesystem::path path = kPrinterProfilePath;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(FileLoc{styleName, 0},
                     "[pdf] standard = \"x4\" needs the CMYK printer profile " + path.string() +
                         " (Debian's libgs-common), which is not installed");
  }
  return readWholeFile(path);
}

}  // namespace gamecomic::publish
